"""Reads the convolution weights of an ONNX model exported by train.py back into CompletionNet,
so that a training run can start from the shipped model (fine-tuning) instead of from scratch.

Debian 12's PyTorch has no ONNX importer and python3-onnx is not a dependency, so this reads the
protobuf wire format directly: ModelProto.graph (field 7) -> GraphProto.node (1) and
.initializer (5); NodeProto.input (1) / op_type (4); TensorProto.dims (1), data_type (2),
float_data (4), name (8), raw_data (9) (field numbers from onnx/onnx.proto).

The exporter folds each BatchNorm into the convolution before it (eval mode), so the file holds
W' = W * gamma / sqrt(var + eps) and b' = beta - mean * gamma / sqrt(var + eps). Loaded back, the
convolution gets W' and its BatchNorm becomes the identity affine map plus b' (running mean 0,
running variance 1 - eps, gamma 1, beta b'): the network computes exactly what the file does
as long as the BatchNorms use their running statistics (train.py --freeze-bn).
"""
import struct

import numpy as np
import torch

FLOAT = 1  # TensorProto.DataType.FLOAT


def _varint(buf, at):
    value = shift = 0
    while True:
        byte = buf[at]
        at += 1
        value |= (byte & 0x7F) << shift
        if not byte & 0x80:
            return value, at
        shift += 7
        if shift > 63:
            raise ValueError("protobuf varint longer than 10 bytes")


def _fields(buf):
    """Yields (field number, wire type, value) of one protobuf message; value is an int for
    varints and fixed-width fields, a memoryview for length-delimited ones."""
    at, end = 0, len(buf)
    while at < end:
        key, at = _varint(buf, at)
        number, wire = key >> 3, key & 7
        if wire == 0:
            value, at = _varint(buf, at)
        elif wire == 1:
            value, at = struct.unpack_from("<Q", buf, at)[0], at + 8
        elif wire == 2:
            n, at = _varint(buf, at)
            if at + n > end:
                raise ValueError("protobuf field runs past the end of its message")
            value, at = buf[at:at + n], at + n
        elif wire == 5:
            value, at = struct.unpack_from("<I", buf, at)[0], at + 4
        else:
            raise ValueError(f"unsupported protobuf wire type {wire}")
        yield number, wire, value


def _tensor(buf):
    dims, dtype, name, raw, floats = [], None, None, None, None
    for number, wire, value in _fields(buf):
        if number == 1:
            if wire == 2:  # packed
                at = 0
                while at < len(value):
                    d, at = _varint(value, at)
                    dims.append(d)
            else:
                dims.append(value)
        elif number == 2:
            dtype = value
        elif number == 4 and wire == 2:
            floats = np.frombuffer(bytes(value), "<f4")
        elif number == 8:
            name = bytes(value).decode()
        elif number == 9:
            raw = bytes(value)
    if dtype != FLOAT:
        return name, None
    data = np.frombuffer(raw, "<f4") if raw is not None else floats
    return name, np.array(data, np.float32).reshape(dims)


def read_convolutions(path):
    """The (weight, bias or None) of every Conv node of the ONNX file, in graph order."""
    with open(path, "rb") as f:
        model = memoryview(f.read())
    graph = next((v for n, w, v in _fields(model) if n == 7 and w == 2), None)
    if graph is None:
        raise ValueError(f"{path}: no graph in the ONNX file")
    initializers, convs = {}, []
    for number, wire, value in _fields(graph):
        if number == 5 and wire == 2:
            name, array = _tensor(value)
            if array is not None:
                initializers[name] = array
        elif number == 1 and wire == 2:
            inputs, op = [], None
            for n, w, v in _fields(value):
                if n == 1:
                    inputs.append(bytes(v).decode())
                elif n == 4:
                    op = bytes(v).decode()
            if op == "Conv":
                convs.append(inputs)
    out = []
    for inputs in convs:
        if inputs[1] not in initializers:
            raise ValueError(f"{path}: Conv weight '{inputs[1]}' is not a float initializer")
        bias = initializers.get(inputs[2]) if len(inputs) > 2 else None
        out.append((initializers[inputs[1]], bias))
    return out


def load_into(model, path):
    """Copies the ONNX file's folded convolutions into `model` (a CompletionNet of the same
    architecture); each Conv2d followed by a BatchNorm2d gets the identity-plus-bias BatchNorm
    described above. Raises ValueError when the architectures differ."""
    convs = read_convolutions(path)
    mods = list(model.modules())
    pairs = []  # (Conv2d, the BatchNorm2d right after it or None)
    for i, m in enumerate(mods):
        if isinstance(m, torch.nn.Conv2d):
            nxt = mods[i + 1] if i + 1 < len(mods) else None
            pairs.append((m, nxt if isinstance(nxt, torch.nn.BatchNorm2d) else None))
    if len(pairs) != len(convs):
        raise ValueError(f"{path}: {len(convs)} convolutions, the model has {len(pairs)}")
    with torch.no_grad():
        for k, ((conv, bn), (w, b)) in enumerate(zip(pairs, convs)):
            if tuple(conv.weight.shape) != w.shape:
                raise ValueError(f"{path}: convolution {k} has shape {w.shape}, the model's is "
                                 f"{tuple(conv.weight.shape)}")
            conv.weight.copy_(torch.from_numpy(w))
            bias = torch.from_numpy(b) if b is not None else torch.zeros(w.shape[0])
            if bn is not None:
                bn.weight.fill_(1.0)
                bn.bias.copy_(bias)
                bn.running_mean.zero_()
                bn.running_var.fill_(1.0 - bn.eps)  # 1 / sqrt(var + eps) = 1 exactly
            elif conv.bias is not None:
                conv.bias.copy_(bias)
            elif b is not None:
                raise ValueError(f"{path}: convolution {k} has a bias the model cannot hold")
    return len(pairs)

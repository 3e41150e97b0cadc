"""Reader for augplan .aprec recordings (plugins/core/recording_format.hpp, framework codec).

Layout: b"AUGPREC1", u64 type-name length, type name; then records of i64 tick, u64 payload
length, payload. Image payloads (RgbImage / DepthImage / LabelImage) start with f64 stamp, then the image as
i32 width, i32 height, i32 channels and the row-major pixels (uint8 for RgbImage, float32 for
DepthImage, uint16 for LabelImage), little-endian.
"""
import struct

import numpy as np

_DTYPE = {"RgbImage": np.uint8, "DepthImage": np.float32, "LabelImage": np.uint16}


def read_images(path):
    """Returns (type_name, [(tick, image ndarray HxW or HxWxC)]) of an image recording."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"AUGPREC1":
        raise ValueError(f"{path}: not an augplan recording (bad magic)")
    (n,) = struct.unpack_from("<Q", data, 8)
    type_name = data[16:16 + n].decode()
    if type_name not in _DTYPE:
        raise ValueError(f"{path}: records {type_name}, expected one of {sorted(_DTYPE)}")
    dt = np.dtype(_DTYPE[type_name])
    pos, out = 16 + n, []
    while pos < len(data):
        if pos + 16 > len(data):
            raise ValueError(f"{path}: truncated record header at byte {pos}")
        tick, size = struct.unpack_from("<qQ", data, pos)
        pos += 16
        w, h, c = struct.unpack_from("<iii", data, pos + 8)
        count = w * h * c
        if 20 + count * dt.itemsize > size:
            raise ValueError(f"{path}: record at tick {tick} is shorter than its {w}x{h}x{c} image")
        img = np.frombuffer(data, dtype=dt, count=count, offset=pos + 20).reshape(h, w, c)
        out.append((tick, img[:, :, 0].copy() if c == 1 else img.copy()))
        pos += size
    return type_name, out

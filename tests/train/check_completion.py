#!/usr/bin/python3
"""tests/train: train.py's composition of a model's output (predict_frames, the one its loss and
monitor use) equals complete.network's on the same frames, at the card's downscale.

  check_completion.py <run folder of completion_consistency.yaml> <model.onnx> <downscale>

Compares the pixels without sparse input (the ones the network fills); the stage's float maths
(OpenCV DNN) and torch's differ by rounding only, so a padding row or a cell off by one shows as
centimetres."""
import os
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "train"))
import downscale as ds  # noqa: E402
import onnx_weights  # noqa: E402
import train  # noqa: E402
from aprec import read_images  # noqa: E402
from model import CompletionNet  # noqa: E402

TOLERANCE_M = 2e-3


def stream(folder, name):
    return np.stack([im for _, im in read_images(os.path.join(folder, name + ".aprec"))[1]])


def main():
    folder, onnx, f = sys.argv[1], sys.argv[2], int(sys.argv[3])
    torch.set_num_threads(1)
    bgr, sp, pr, net = (stream(folder, s) for s in ("rgb", "gradient", "gradient_nearest", "network"))
    model = CompletionNet()
    onnx_weights.load_into(model, onnx)
    model.eval()
    if f > 1:
        sp_in = ds.pool_nearest_valid(sp, f)
        pr_in = ds.nearest_fill(sp_in)
    else:
        sp_in, pr_in = sp, pr
    with torch.no_grad():
        mine = train.predict_frames(model, bgr, sp_in, pr_in, pr, None, f)
    mine = np.maximum(mine, 1e-3)  # the stage never outputs 0 where it predicted
    filled = sp <= 0
    err = np.abs(mine - net)[filled]
    print(f"{len(bgr)} frames, {filled.sum()} filled pixels: max |train.py - complete.network| = {err.max():.2e} m, "
          f"mean {err.mean():.2e} m (tolerance {TOLERANCE_M} m)")
    if not err.max() <= TOLERANCE_M:
        print("FAIL: train.py does not compose the model's output as complete.network does")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""complete.network's `downscale: f` input path, in numpy, so that a network can be trained for it.

The stage (plugins/complete/src/network_completer.cpp) runs the model at 1/f of the frame:
colour area-averaged, each f x f cell of the sparse depth keeping its nearest valid sample, the
prior channel the nearest fill of that; the predicted residual and b are upsampled bilinearly and
the residual is added to the nearest fill of the full-resolution sparse depth. These functions are
the same operations on (N, H, W) arrays; `nearest_fill` reproduces the C++ nearest_fill exactly,
ties included (checked against the `*_nearest` streams of make_dataset.py by `--check`):

  /usr/bin/python3 tools/train/downscale.py --check out/train_data/train/some_world.npz
"""
import argparse

import numpy as np


def pool_nearest_valid(depth, f):
    """(N, H, W) depth (0 = invalid) -> (N, H/f, W/f): the smallest valid value of each f x f cell."""
    n, h, w = depth.shape
    if h % f or w % f:
        raise ValueError(f"frame {w}x{h} is not a multiple of {f}")
    cells = depth.reshape(n, h // f, f, w // f, f).transpose(0, 1, 3, 2, 4).reshape(n, h // f, w // f, f * f)
    big = np.where(cells > 0, cells, np.inf if cells.dtype.kind == "f" else np.iinfo(cells.dtype).max)
    out = big.min(-1)
    return np.where(cells.max(-1) > 0, out, 0).astype(depth.dtype)


def area_mean(image, f):
    """(N, H, W, C) image -> (N, H/f, W/f, C) float32 cell means rounded to integers, as
    cv::INTER_AREA at an integer factor gives them for the stage's 8-bit colour image."""
    n, h, w, c = image.shape
    return np.floor(image.reshape(n, h // f, f, w // f, f, c).astype(np.float32).mean((2, 4)) + 0.5)


def nearest_fill(depth):
    """(N, H, W) depth (0 = invalid) -> the value of the nearest valid pixel (Euclidean; ties: the
    upper row in a column, then the leftmost column), as augplan::complete::nearest_fill. A frame
    without any valid pixel stays 0."""
    n, h, w = depth.shape
    out = np.zeros_like(depth)
    rows = np.arange(h)[:, None]
    cols = np.arange(w)
    for i in range(n):
        valid = depth[i] > 0
        if not valid.any():
            continue
        # Pass 1, per column: the nearest valid row; a tie goes to the one above.
        up = np.maximum.accumulate(np.where(valid, rows, -1), axis=0)
        down = np.minimum.accumulate(np.where(valid, rows, h + w + 1)[::-1], axis=0)[::-1]
        take_down = (down <= h - 1) & ((up < 0) | (down - rows < rows - up))
        near_row = np.where(take_down, down, up)
        # Pass 2, per row: argmin over the columns q with a valid pixel of (x - q)^2 + g(q)^2;
        # argmin keeps the first (leftmost) of equal values. Squares of pixel offsets fit int32.
        qs = np.nonzero(valid.any(0))[0]
        g2 = ((near_row[:, qs] - rows) ** 2).astype(np.int32)                 # (y, q)
        d2 = ((cols[:, None] - qs[None, :]) ** 2).astype(np.int32)          # (x, q)
        q = qs[np.argmin(d2[None, :, :] + g2[:, None, :], axis=2)]          # (y, x)
        r = np.take_along_axis(near_row, q, axis=1)
        out[i] = depth[i][r, q]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", required=True, metavar="NPZ", help="a make_dataset.py file: compare with its *_nearest streams")
    ap.add_argument("--frames", type=int, default=4)
    args = ap.parse_args()
    with np.load(args.check) as z:
        worst = 0.0
        for s in ("gradient", "uniform", "raw", "raw_cut"):
            if s not in z:
                continue
            sp, ref = z[s][:args.frames], z[s + "_nearest"][:args.frames]
            mine = nearest_fill(sp)
            diff = float((mine != ref).mean())
            worst = max(worst, diff)
            print(f"{s}: {diff * 100:.4f} % of pixels differ from the C++ nearest fill")
    return 0 if worst == 0.0 else 1


if __name__ == "__main__":
    raise SystemExit(main())

"""The segments of configs/real_splits.yaml (docs/depth-completion.md, "Real data"): one reader for
the training-set tool, the calibration tool and the split test."""
import os

import yaml  # Debian's python3-yaml

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SPLITS = os.path.join(REPO, "configs", "real_splits.yaml")


def load(path=SPLITS):
    """{source folder: {use: value}} as written (a use is [first, last] or a list of names)."""
    with open(path) as f:
        return yaml.safe_load(f)


def segments(use, path=SPLITS):
    """{source folder: (first, last)} of every index segment of one use (train, calibration,
    validation), both ends inclusive."""
    out = {}
    for source, uses in load(path).items():
        seg = uses.get(use)
        if seg and all(isinstance(x, int) for x in seg):
            if len(seg) != 2 or seg[1] < seg[0]:
                raise SystemExit(f"{path}: {source}.{use}: expected [first, last] with first <= last, got {seg}")
            out[source] = (seg[0], seg[1])
    return out

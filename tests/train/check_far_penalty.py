#!/usr/bin/python3
"""train.py's --far-penalty: within FAR_PENALTY_RANGE an over-estimate (surface predicted farther
than it is) costs W times an equal under-estimate in the L1 term, beyond it both cost the same, and
W = 1 is the symmetric loss; the evaluation's hidden_near_bias is the signed error of near pixels
without input. Usage: check_far_penalty.py <repository root>"""
import os
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.join(sys.argv[1], "tools", "train"))
import train  # noqa: E402

errors = []


def loss(pred, truth, w):
    """L1 + NLL of one pixel at a fixed b, weighting off so the terms are comparable."""
    p = torch.tensor([[[[pred]]]], dtype=torch.float32)
    b = torch.full_like(p, 0.05)
    return train.loss_fn(p, b, np.array([[[truth]]], np.float32), "metres", w)[0].item()


near, far = 2.0, 5.0  # truth in m, inside and outside FAR_PENALTY_RANGE
assert near <= train.FAR_PENALTY_RANGE < far
for w in (1.0, 2.0, 3.0):
    over, under = loss(near + 0.1, near, w), loss(near - 0.1, near, w)
    # L1 part: 0.1 * w vs 0.1; the NLL part is the same for both
    if abs((over - under) - 0.1 * (w - 1.0)) > 1e-5:
        errors.append(f"far_penalty {w}: over-estimate {over:.6f} vs under-estimate {under:.6f} at {near} m, "
                      f"expected a difference of {0.1 * (w - 1.0):.3f}")
    over, under = loss(far + 0.1, far, w), loss(far - 0.1, far, w)
    if abs(over - under) > 1e-5:
        errors.append(f"far_penalty {w}: {over:.6f} vs {under:.6f} at {far} m, beyond the range; expected equal")

if errors:
    print("FAIL:\n  " + "\n  ".join(errors))
    sys.exit(1)
print(f"PASS: --far-penalty weighs near over-estimates (<= {train.FAR_PENALTY_RANGE} m) only")

#!/usr/bin/python3
"""train.py's --far-penalty: within FAR_PENALTY_RANGE an over-estimate (surface predicted farther
than it is) costs W times an equal under-estimate in the L1 term, beyond it both cost the same, and
W = 1 is the symmetric loss; the evaluation's hidden_near_bias is the signed error of near pixels
without input. --textureless-weight W: the marked pixels' terms count W times. Usage: check_far_penalty.py <repository root>"""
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

# --textureless-weight: a marked pixel's whole term (L1 + NLL) counts W times an unmarked one's;
# two pixels of equal error, one marked: the weights normalised to mean 1 are 2W/(W+1) and 2/(W+1).
for w in (1.0, 3.0):
    p = torch.tensor([[[[2.1, 2.1]]]], dtype=torch.float32)
    b = torch.full_like(p, 0.05)
    truth = np.array([[[2.0, 2.0]]], np.float32)
    marked = np.array([[[True, False]]])
    got = train.loss_fn(p, b, truth, "metres", 1.0, marked, w)[0].item()
    plain = train.loss_fn(p, b, truth, "metres")[0].item()
    if abs(got - plain) > 1e-5:  # equal errors: the normalised weights average to 1 either way
        errors.append(f"textureless_weight {w}: equal errors give {got:.6f}, expected {plain:.6f}")
    p = torch.tensor([[[[2.3, 2.1]]]], dtype=torch.float32)  # the marked pixel 0.3 m off, the other 0.1 m
    got = train.loss_fn(p, b, truth, "metres", 1.0, marked, w)[0].item()
    term = lambda e: e + e / 0.05 + np.log(0.05)
    want = (2 * w / (w + 1) * term(0.3) + 2 / (w + 1) * term(0.1)) / 2
    if abs(got - want) > 1e-4:
        errors.append(f"textureless_weight {w}: loss {got:.6f}, expected {want:.6f}")

if errors:
    print("FAIL:\n  " + "\n  ".join(errors))
    sys.exit(1)
print(f"PASS: --far-penalty weighs near over-estimates (<= {train.FAR_PENALTY_RANGE} m) only; "
      "--textureless-weight weighs the marked pixels")

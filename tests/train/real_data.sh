#!/bin/sh
# Usage: real_data.sh <augplan binary> <scratch folder>   (run from the repository root)
# Real-domain training data (issue 16): the split file is kept by the pipelines and tools, the
# real-frame loader gives the streams train.py needs with targets = the real depth, the data set is
# deterministic (two builds byte-identical), and a few training steps mixing real and synthetic
# frames with colour dropout / misregistration lower the loss on a fixed batch.
# Skips (exit 77) without torch/numpy/yaml or without ../shared/data/tum_fr1_rpy_subset.
set -e
PY=${AUGPLAN_TRAIN_PYTHON:-/usr/bin/python3}
if ! "$PY" -c "import torch, numpy, yaml" 2>/dev/null; then
  echo "SKIP: $PY cannot import torch, numpy and yaml (Debian: python3-torch python3-numpy python3-yaml)"
  exit 77
fi
if [ ! -d ../shared/data/tum_fr1_rpy_subset ]; then
  echo "SKIP: ../shared/data/tum_fr1_rpy_subset is absent"
  exit 77
fi
BIN=$1
DATA=$2
rm -rf "$DATA"
"$PY" tests/train/check_real_splits.py .
for run in a b; do
  "$PY" tools/train/make_dataset.py --binary "$BIN" --out "$DATA/real_$run" --real --real-max-frames 3 --threads 1
done
for f in train/real_tum_train calibration/real_tum_calibration; do
  cmp "$DATA/real_a/$f.npz" "$DATA/real_b/$f.npz" || { echo "FAIL: $f.npz differs between two builds"; exit 1; }
done
"$PY" - "$DATA/real_a" <<'PYEOF'
import sys, numpy as np
sys.path.insert(0, "tools/train")
import train
real, files = train.load_split(sys.argv[1] + "/train", train.REAL_INPUTS)
assert len(files) == 1 and real["truth"].shape == (3, 240, 320), real["truth"].shape
assert real["rgb"].shape == (3, 240, 320, 3)
valid = (real["truth"] > 0).mean()
assert 0.6 < valid < 0.95, f"valid target fraction {valid}"  # fr1/rpy: 77 % on average
for s in ("gradient", "uniform"):
    sp, tr = real[s].astype(int), real["truth"].astype(int)
    kept = sp > 0
    frac = kept.mean()
    # The sparse input is the real depth at the kept pixels (no noise added: the sensor is real).
    assert (sp[kept] == tr[kept]).all(), s + ": sparse pixels differ from the target"
    assert (0.2 < frac < 0.45) if s == "gradient" else (0.015 < frac < 0.04), f"{s}: kept fraction {frac}"
    assert (real[s + "_nearest"] > 0).mean() > 0.99, s + ": nearest prior has holes"
print("PASS: real loader", {k: v.shape for k, v in real.items()})
PYEOF
# Synthetic part of the mix: one built-in world, 4 views.
"$PY" tools/train/make_dataset.py --binary "$BIN" --out "$DATA/synth" --seeds 1 --views 4 --no-val \
  --layouts four_rooms
"$PY" tools/train/train.py --data "$DATA/synth" --real "$DATA/real_a" --real-fraction 0.5 \
  --colour-dropout 0.3 --colour-shift 0.3 --smoke --steps 20 --batch 4 --crop 64 96 --threads 1
echo "PASS: real split, deterministic real data set, mixed real/synthetic smoke training"

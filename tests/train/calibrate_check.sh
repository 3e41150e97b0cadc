#!/bin/sh
# Usage: calibrate_check.sh <augplan binary> <scratch folder>   (run from the repository root)
# tools/train/calibrate.py on generated worlds (--generated): a block fitted and written into a
# copy of the simulation card (appended, as that card has none; then replaced in place), the
# rest of the card byte for byte; validation seeds refused.
set -e
PY=${AUGPLAN_TRAIN_PYTHON:-/usr/bin/python3}
if ! "$PY" -c "import numpy, yaml" 2>/dev/null; then
  echo "SKIP: $PY cannot import numpy and yaml"; exit 77
fi
BIN=$1
D=$2
rm -rf "$D"; mkdir -p "$D"
# A copy of the card that names the shipped model by its absolute path.
sed "s#^model: .*#model: $PWD/models/augplan_completion_sim.onnx#" models/augplan_completion_sim.yaml > "$D/card.yaml"
cp "$D/card.yaml" "$D/card_before.yaml"
! grep -q "^calibration:" "$D/card.yaml"
"$PY" tools/train/calibrate.py --binary "$BIN" --card "$D/card.yaml" --generated 1999 1999 --views 2 \
  --output-dir "$D/out" > "$D/fit1.log"
grep -q "pooled .* unobserved pixels of eval_network" "$D/fit1.log" || { cat "$D/fit1.log"; exit 1; }
# The block is appended; everything before it is the card as it was.
n=$(wc -c < "$D/card_before.yaml")
head -c "$n" "$D/card.yaml" | cmp - "$D/card_before.yaml"
"$PY" - "$D/card.yaml" <<'PYEOF'
import sys, yaml
c = yaml.safe_load(open(sys.argv[1]))["calibration"]
assert "generated train-split worlds 1999-1999 x 2 views" in c["fitted_on"], c["fitted_on"]
assert len(c["b"]) == len(c["scale"]) >= 3, c
assert all(b2 > b1 for b1, b2 in zip(c["b"], c["b"][1:])), c["b"]
assert all(0.2 < s < 5 for s in c["scale"]), c["scale"]
PYEOF
# Fitted again with --check: the block is replaced, not added twice, and the check runs.
"$PY" tools/train/calibrate.py --binary "$BIN" --card "$D/card.yaml" --generated 1999 1999 --views 2 \
  --output-dir "$D/out2" --check > "$D/fit2.log"
test "$(grep -c '^calibration:' "$D/card.yaml")" = 1
grep -q "calibrated b: ece" "$D/fit2.log" || { cat "$D/fit2.log"; exit 1; }
# Validation seeds are never fitted on.
if "$PY" tools/train/calibrate.py --binary "$BIN" --card "$D/card.yaml" --generated 2000 2001 \
    --output-dir "$D/out3" > "$D/refused.log" 2>&1; then
  echo "FAIL: validation seeds 2000-2001 were accepted"; exit 1
fi
grep -q "expected train-split seeds within 1000-1999" "$D/refused.log" || { cat "$D/refused.log"; exit 1; }
# --generated runs the synthetic evaluation pipeline; another one given with it is an error.
if "$PY" tools/train/calibrate.py --binary "$BIN" --card "$D/card.yaml" --generated 1999 1999 \
    --pipeline pipelines/depth_calibration_real.yaml --output-dir "$D/out4" > "$D/pipeline.log" 2>&1; then
  echo "FAIL: --generated with --pipeline was accepted"; exit 1
fi
grep -q "give no --pipeline with it" "$D/pipeline.log" || { cat "$D/pipeline.log"; exit 1; }
echo "PASS: calibrate.py --generated fits, writes and replaces the block; validation seeds refused"

#!/bin/sh
# Usage: smoke_train.sh <augplan binary> <scratch folder>   (run from the repository root)
set -e
PY=${AUGPLAN_TRAIN_PYTHON:-/usr/bin/python3}  # Debian torch lives there
if ! "$PY" -c "import torch, numpy" 2>/dev/null; then
  echo "SKIP: $PY cannot import torch and numpy (Debian: apt install python3-torch python3-numpy)"
  exit 77
fi
BIN=$1
DATA=$2
rm -rf "$DATA"
# The plugins sit next to the binary's installation tree (build/lib/augplan/plugins).
# Two built-in layouts and two generated worlds (train-split seeds 1000 and 1001).
"$PY" tools/train/make_dataset.py --binary "$BIN" --out "$DATA" --seeds 1 --views 4 --no-val \
  --layouts four_rooms office_corridor --generated 2 --generated-views 2
for f in four_rooms_0001 office_corridor_0001 gen_apartment_1000 gen_office_1001; do
  test -f "$DATA/train/$f.npz" || { echo "FAIL: $DATA/train/$f.npz missing"; exit 1; }
done
"$PY" tools/train/train.py --data "$DATA" --smoke --steps 20 --batch 4 --crop 64 96
# Checkpoint and resume: 10 steps, then 5 more from the checkpoint.
"$PY" tools/train/train.py --data "$DATA" --steps 10 --batch 2 --crop 64 96 --threads 1 \
  --checkpoint "$DATA/ck.pt" --out "$DATA/model" > "$DATA/run1.log"
"$PY" tools/train/train.py --data "$DATA" --steps 15 --batch 2 --crop 64 96 --threads 1 \
  --checkpoint "$DATA/ck.pt" --resume --out "$DATA/model" > "$DATA/run2.log"
grep -q "resumed .* at step 10" "$DATA/run2.log" || { echo "FAIL: no resume"; cat "$DATA/run2.log"; exit 1; }
"$PY" -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['steps'] == 15, s['steps']" "$DATA/model/train_log.json"
test -s "$DATA/model/augplan_completion.onnx"
echo "PASS: dataset with generated worlds, smoke training, checkpoint/resume"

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
# A fresh set starts later in the train split (--generated-first) and never runs past its end.
if "$PY" tools/train/make_dataset.py --binary "$BIN" --out "$DATA/past_end" --seeds 0 --no-val \
    --generated 2 --generated-first 999 > "$DATA/past_end.log" 2>&1; then
  echo "FAIL: --generated-first 999 --generated 2 ran past the train split"; exit 1
fi
grep -q "train split has only 1000 seeds" "$DATA/past_end.log" || { cat "$DATA/past_end.log"; exit 1; }
for f in four_rooms_0001 office_corridor_0001 gen_apartment_1000 gen_office_1001; do
  test -f "$DATA/train/$f.npz" || { echo "FAIL: $DATA/train/$f.npz missing"; exit 1; }
done
"$PY" tools/train/train.py --data "$DATA" --smoke --steps 20 --batch 4 --crop 64 96
# The far penalty: a few steps with it; a weight that would make the loss unbounded is refused.
"$PY" tools/train/train.py --data "$DATA" --smoke --steps 20 --batch 4 --crop 64 96 --far-penalty 2 > "$DATA/far.log"
if "$PY" tools/train/train.py --data "$DATA" --smoke --steps 5 --far-penalty 0 > "$DATA/far0.log" 2>&1; then
  echo "FAIL: --far-penalty 0 was accepted"; exit 1
fi
grep -q "expected > 0" "$DATA/far0.log" || { cat "$DATA/far0.log"; exit 1; }
# The textureless weight: the frames carry the material stream; a few steps with it; 0 is refused.
"$PY" -c "import numpy as np,sys; m=np.load(sys.argv[1])['material']; assert m.shape == np.load(sys.argv[1])['truth'].shape and (m == 2).any(), m.shape" "$DATA/train/gen_apartment_1000.npz"
"$PY" tools/train/train.py --data "$DATA" --smoke --steps 20 --batch 4 --crop 64 96 --textureless-weight 3 > "$DATA/tl.log"
if "$PY" tools/train/train.py --data "$DATA" --smoke --steps 5 --textureless-weight 0 > "$DATA/tl0.log" 2>&1; then
  echo "FAIL: --textureless-weight 0 was accepted"; exit 1
fi
grep -q "expected > 0" "$DATA/tl0.log" || { cat "$DATA/tl0.log"; exit 1; }
# Checkpoint and resume: 10 steps, then 5 more from the checkpoint.
"$PY" tools/train/train.py --data "$DATA" --steps 10 --batch 2 --crop 64 96 --threads 1 \
  --checkpoint "$DATA/ck.pt" --out "$DATA/model" > "$DATA/run1.log"
"$PY" tools/train/train.py --data "$DATA" --steps 15 --batch 2 --crop 64 96 --threads 1 \
  --checkpoint "$DATA/ck.pt" --resume --out "$DATA/model" > "$DATA/run2.log"
grep -q "resumed .* at step 10" "$DATA/run2.log" || { echo "FAIL: no resume"; cat "$DATA/run2.log"; exit 1; }
"$PY" -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['steps'] == 15, s['steps']" "$DATA/model/train_log.json"
test -s "$DATA/model/augplan_completion.onnx"
# Fine-tuning start: the shipped model read back (0 steps) exports to the same bytes, and a few
# steps from it run with frozen BatchNorm statistics.
"$PY" tools/train/train.py --data "$DATA" --minutes 0 --threads 1 --init-onnx models/augplan_completion.onnx \
  --out "$DATA/init0" > "$DATA/init0.log"
cmp models/augplan_completion.onnx "$DATA/init0/augplan_completion.onnx" ||
  { echo "FAIL: the shipped model read back by --init-onnx exports different bytes"; exit 1; }
"$PY" tools/train/train.py --data "$DATA" --steps 5 --batch 2 --crop 64 96 --threads 1 \
  --init-onnx models/augplan_completion.onnx --out "$DATA/init5" > "$DATA/init5.log"
grep -q "initialised 25 convolutions" "$DATA/init5.log" || { echo "FAIL: no init"; cat "$DATA/init5.log"; exit 1; }
"$PY" -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['freeze_bn'] and s['steps'] == 5, s" "$DATA/init5/train_log.json"
# The draft card next to the fine-tuned model: the start card's contract, the new file, no calibration.
"$PY" - "$DATA/init5/augplan_completion.yaml" models/augplan_completion.yaml <<'PYEOF'
import sys, yaml
new, old = (yaml.safe_load(open(p)) for p in sys.argv[1:3])
assert new["model"] == "augplan_completion.onnx", new["model"]
assert new["description"].startswith("DRAFT written by train.py"), new["description"]
assert "calibration" in old and "calibration" not in new, sorted(new)
del old["calibration"]
for k in old:
    assert k == "description" or new[k] == old[k], k
PYEOF
# Training for complete.network's downscale 2: the numpy nearest fill equals the C++ one (the
# *_nearest streams), a smoke run's loss falls, the draft card says input.downscale 2, and a crop
# that does not halve into multiples of 16 is refused.
"$PY" tools/train/downscale.py --check "$DATA/train/four_rooms_0001.npz"
"$PY" tools/train/downscale.py --check "$DATA/train/gen_office_1001.npz"
"$PY" tools/train/train.py --data "$DATA" --smoke --steps 20 --batch 4 --crop 64 96 --downscale 2 > "$DATA/ds2.log"
grep -q "PASS" "$DATA/ds2.log" || { cat "$DATA/ds2.log"; exit 1; }
"$PY" tools/train/train.py --data "$DATA" --steps 3 --batch 2 --crop 64 96 --threads 1 --downscale 2 \
  --init-onnx models/augplan_completion.onnx --out "$DATA/init_ds2" > "$DATA/init_ds2.log"
"$PY" - "$DATA/init_ds2/augplan_completion.yaml" "$DATA/init_ds2/train_log.json" <<'PYEOF'
import json, sys, yaml
card, log = yaml.safe_load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert card["input"]["downscale"] == 2, card["input"]
assert log["downscale"] == 2 and log["steps"] == 3, log
PYEOF
# complete.network runs that model at the card's downscale, and composes its output as train.py does.
MODEL_DS2="$(cd "$DATA/init_ds2" && pwd)/augplan_completion.onnx"
"$BIN" run tests/train/completion_consistency.yaml "vars.model=$MODEL_DS2" --output-dir "$DATA/consistency" \
  --quiet --log-level warn
"$PY" tests/train/check_completion.py "$DATA/consistency" "$MODEL_DS2" 2
if "$PY" tools/train/train.py --data "$DATA" --smoke --steps 2 --crop 48 96 --downscale 2 > "$DATA/ds_crop.log" 2>&1; then
  echo "FAIL: --crop 48 96 --downscale 2 was accepted"; exit 1
fi
grep -q "expected multiples of 32" "$DATA/ds_crop.log" || { cat "$DATA/ds_crop.log"; exit 1; }
echo "PASS: dataset with generated worlds, smoke training, checkpoint/resume, fine-tuning from ONNX, draft card, downscale 2"

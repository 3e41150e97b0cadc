#!/bin/sh
# Retrains the shipped depth-completion model from scratch (see tools/train/README.md):
# 1. the training set (pipelines/make_training_set.yaml over 96 + 6 worlds, ~6 min on 2 cores),
# 2. training on the CPU for a fixed wall-clock budget (default 45 min) and ONNX export.
# Usage: tools/train/train.sh [data folder] [minutes]
set -e
cd "$(dirname "$0")/../.."
DATA=${1:-out/train_data}
MINUTES=${2:-45}
/usr/bin/python3 tools/train/make_dataset.py --out "$DATA"
/usr/bin/python3 tools/train/train.py --data "$DATA" --minutes "$MINUTES" --out models

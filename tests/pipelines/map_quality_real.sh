#!/usr/bin/env bash
# Table III on real data in a tiny configuration: the first 8 TUM fr1/rpy frames mapped three
# ways (pipelines/paper/map_quality_real.yaml) through `augplan sweep` and `augplan collect
# --layout map_quality`; the table must hold the sanity row and augmented must beat sparse.
#   bash tests/pipelines/map_quality_real.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
cd "$(dirname "$0")/../.."
if [[ ! -d ../shared/data/tum_fr1_rpy_subset ]]; then
  echo "SKIP: ../shared/data/tum_fr1_rpy_subset (beside the repository) is absent"
  exit 77
fi
augplan="$build/bin/augplan"
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$augplan" sweep pipelines/paper/map_quality_real.yaml -m vars.sensor=full,sparse,augmented vars.frames=8 \
  --out "$t/mq" --jobs 2 --progress-interval 60 > "$t/mq.log" 2>&1 || { cat "$t/mq.log"; fail "real map-quality sweep"; }
"$augplan" collect "$t/mq" --layout map_quality > /dev/null
table="$t/mq/collect/table_map_quality.md"
cat "$table"
# row SENSOR COLUMN: the table's number (no % / mm) in column 2 (FP), 3 (FN), 4 (coverage), 5 (RMSE).
row() { awk -F'|' -v s=" $1 " -v c=$(($2 + 1)) '$2 == s { gsub(/[ %a-z]/, "", $c); print $c }' "$table"; }
check() {  # check EXPRESSION TEXT: awk-evaluated condition on the numbers
  awk "BEGIN { exit !($1) }" || fail "$2"
}
[[ -n "$(row sparse 2)" && -n "$(row augmented 2)" && -n "$(row full 2)" ]] || fail "table lacks a row"
fp_s=$(row sparse 2) cov_s=$(row sparse 4) fp_a=$(row augmented 2) cov_a=$(row augmented 4)
# The reference integrated against itself.
check "$(row full 2) == 0 && $(row full 3) == 0 && $(row full 4) == 100" "full is not FP 0 / FN 0 / coverage 100 %"
# Measured on these 8 frames (shipped network of 2026-12-23): sparse FP 55.1 %, coverage 46.2 %;
# augmented FP 10.8 %, coverage 91.4 %. Bounds with margin for a retrained network.
check "$cov_a > $cov_s + 20" "augmented coverage $cov_a % not 20 points above sparse's $cov_s %"
check "$fp_a < 20 && $fp_a < $fp_s / 2" "augmented FP $fp_a % (sparse $fp_s %): expected < 20 % and under half of sparse's"
check "$cov_s > 30 && $cov_s < 70" "sparse coverage $cov_s % outside the measured 46 % +- 20 points"
echo "ok: sparse FP $fp_s % coverage $cov_s %; augmented FP $fp_a % coverage $cov_a %"

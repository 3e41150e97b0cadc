#!/usr/bin/env bash
# The paper's studies, end to end: maps, sweeps, tables and figures (docs/results.md).
#   bash tools/paper/run_studies.sh --quick            # this 2-core machine, < 30 min
#   bash tools/paper/run_studies.sh --full [--backend slurm] [-- extra sweep args]
# Environment: BUILD_DIR (default build), OUT (default out/paper), JOBS (default: cores).
# Every sweep resumes: rerunning the same command skips finished cells.
set -euo pipefail
cd "$(dirname "$0")/../.."

profile=quick
backend=local
extra=()
while (($#)); do
  case "$1" in
    --quick) profile=quick ;;
    --full) profile=full ;;
    --backend) backend=$2; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "usage: bash tools/paper/run_studies.sh [--quick|--full] [--backend local|slurm] [-- sweep args]" >&2; exit 2 ;;
  esac
  shift
done
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-out/paper}
JOBS=${JOBS:-$(nproc)}
augplan="$BUILD_DIR/bin/augplan"
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
sweep() { "$augplan" sweep --backend "$backend" --jobs "$JOBS" "$@" "${extra[@]}"; }
wait_slurm() { [[ "$backend" == slurm ]] && "$augplan" sweep --status "$1" --wait 86400 || true; }
start=$(date +%s)

echo "== Table I: depth completion (held-out synthetic worlds and real frames)"
/usr/bin/python3 tools/train/eval_depth.py --binary "$augplan" --out "$OUT/depth" $([[ $profile == quick ]] && echo "--views 5") || echo "depth evaluation failed (see above)"

echo "== Table III: map quality (four_rooms tour, every sensor variant)"
sweep --sweep sweeps/map_quality.yaml --out "$OUT/map_quality"; wait_slurm "$OUT/map_quality"
"$augplan" collect "$OUT/map_quality" --layout map_quality

echo "== Table II (bottom): global planning in the industrial hall"
sweep --sweep sweeps/global_maps.yaml --out "$OUT/global_maps"; wait_slurm "$OUT/global_maps"
sweep --sweep "sweeps/global_$profile.yaml" --out "$OUT/global_$profile" vars.map_dir="$OUT/global_maps/maps"
wait_slurm "$OUT/global_$profile"
"$augplan" collect "$OUT/global_$profile" --layout global --stage judge --bar success
"$augplan" collect "$OUT/global_$profile" --layout global --stage judge_world --out "$OUT/global_$profile/collect_world"

echo "== Table II (top): online planning in four_rooms"
sweep --sweep "sweeps/online_$profile.yaml" --out "$OUT/online_$profile"; wait_slurm "$OUT/online_$profile"
"$augplan" collect "$OUT/online_$profile" --layout online --bar success --dist path_length --trajectories

echo "== Online planning over unseen generated worlds (test seeds)"
sweep --sweep "sweeps/online_generated_$profile.yaml" --out "$OUT/online_generated_$profile"
wait_slurm "$OUT/online_generated_$profile"
"$augplan" collect "$OUT/online_generated_$profile" --layout online

echo "done in $(( $(date +%s) - start )) s; tables: $OUT/*/collect/table_*.md"

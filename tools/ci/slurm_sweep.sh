#!/usr/bin/env bash
# CI: a small sweep (6 cells of tests/sweep/pipelines/tiny.yaml) through the Slurm backend on a
# real single-node cluster (tools/ci/slurm_cluster.sh), then checks that every cell is DONE and
# that `augplan collect` writes the CSV. Usage: bash tools/ci/slurm_sweep.sh [BUILD_DIR]
# SLURM_SWEEP_USE_RUNNING=1: use the cluster SLURM_CONF points at instead of starting one.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-${BUILD_DIR:-build}}
BIN=$BUILD/bin/augplan
start_s=$SECONDS
if [[ ${SLURM_SWEEP_USE_RUNNING:-0} != 1 ]]; then
  bash tools/ci/slurm_cluster.sh start
  trap 'bash tools/ci/slurm_cluster.sh stop' EXIT
  export SLURM_CONF=${SLURM_CI_DIR:-/tmp/augplan-slurm}/slurm.conf
fi
work=$(mktemp -d /tmp/augplan-slurm-sweep.XXXXXX)
out=$work/sweep
"$BIN" sweep tests/sweep/pipelines/tiny.yaml -m noise.params.sigma=0,0.5,1 --trials 2 --out "$out" \
  --backend slurm --jobs 4 --timeout 60 --plugin-path "$BUILD/test_plugins/good"
grep -q -- '--array=0-5%4' "$out/slurm/sweep.sbatch"
status=0
"$BIN" sweep --status "$out" --wait 120 || status=$?
done_cells=$(find "$out" -mindepth 2 -maxdepth 2 -name DONE | wc -l)
if [[ $status -ne 0 || $done_cells -ne 6 ]]; then
  echo "slurm_sweep: FAILED: $done_cells of 6 cells done (status exit $status)" >&2
  for f in "$out"/*/slurm.out "$out"/*/log.txt; do [[ -f $f ]] && { echo "--- $f" >&2; tail -n 20 "$f" >&2; }; done
  squeue -a >&2 || true
  exit 1
fi
"$BIN" collect "$out"
rows=$(($(wc -l < "$out/collect/results.csv") - 1))
if [[ $rows -ne 30 ]]; then  # 6 cells x (4 records + 1 summary)
  echo "slurm_sweep: FAILED: results.csv has $rows rows, expected 30" >&2
  exit 1
fi
grep -q "cell 0: done" "$out/0/slurm.out"
rm -rf "$work"
echo "slurm_sweep: ok, 6 cells through Slurm in $((SECONDS - start_s)) s"

#!/usr/bin/env bash
# ctest sweep_slurm: the Slurm backend end to end (tools/ci/slurm_sweep.sh). Uses a reachable
# cluster, or (as root) starts a private single-node one. Without Slurm: skipped (exit 77), but
# with CI=true a missing Slurm is a failure.
set -uo pipefail
BUILD=$1
SRC=$(cd "$(dirname "$0")/../.." && pwd)
if ! command -v sbatch >/dev/null; then
  if [[ ${CI:-} == true ]]; then
    echo "FAIL: CI=true but sbatch is not installed (tools/setup.sh installs slurm-wlm and munge)" >&2
    exit 1
  fi
  echo "SKIPPED: sbatch not found; install slurm-wlm and munge (CI runs this test for real)"
  exit 77
fi
if sinfo -h >/dev/null 2>&1; then
  export SLURM_SWEEP_USE_RUNNING=1
elif [[ $(id -u) -eq 0 ]]; then
  export SLURM_CI_DIR=/tmp/augplan-slurm-test-$$ SLURM_CI_PORT=6927
else
  [[ ${CI:-} == true ]] && { echo "FAIL: CI=true but no Slurm cluster is reachable" >&2; exit 1; }
  echo "SKIPPED: no Slurm cluster reachable (sinfo fails) and not root to start one"
  exit 77
fi
rc=0
bash "$SRC/tools/ci/slurm_sweep.sh" "$BUILD" || rc=$?
[[ -n ${SLURM_CI_DIR:-} ]] && rm -rf "$SLURM_CI_DIR"
exit $rc

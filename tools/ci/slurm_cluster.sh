#!/usr/bin/env bash
# A real single-node Slurm cluster on localhost for CI (Debian 12, run as root):
#   bash tools/ci/slurm_cluster.sh start   install slurm-wlm + munge when missing, start munged,
#                                          slurmctld and slurmd, wait until the node is idle
#   bash tools/ci/slurm_cluster.sh stop    stop the daemons this script started
# Everything lives in $SLURM_CI_DIR (default /tmp/augplan-slurm); clients find the cluster through
# SLURM_CONF=$SLURM_CI_DIR/slurm.conf (printed by `start`). Ports: $SLURM_CI_PORT and +1 (6917/6918,
# not Slurm's defaults, so a real installation on the machine is left alone).
set -euo pipefail

D=${SLURM_CI_DIR:-/tmp/augplan-slurm}
PORT=${SLURM_CI_PORT:-6917}
WAIT_S=${SLURM_CI_WAIT:-60}
CONF=$D/slurm.conf

log_tail() {
  for f in "$D"/slurmctld.log "$D"/slurmd.log "$D"/munged.log; do
    [[ -f $f ]] && { echo "--- $f (last 30 lines)" >&2; tail -n 30 "$f" >&2; }
  done
  return 0
}

stop() {
  for name in slurmd slurmctld munged; do
    local pidfile=$D/$name.pid
    [[ -f $pidfile ]] || continue
    local pid
    pid=$(cat "$pidfile")
    if [[ -n $pid ]] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
    fi
    rm -f "$pidfile"
  done
  echo "slurm_cluster: stopped"
}

start() {
  if [[ $(id -u) -ne 0 ]]; then
    echo "slurm_cluster: must run as root (CI runs as root)" >&2
    exit 2
  fi
  if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    echo "slurm_cluster: installing slurm-wlm and munge"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends slurm-wlm munge
  fi
  mkdir -p "$D"/state "$D"/spool "$D"/munge
  stop >/dev/null 2>&1 || true

  # munge: a key of our own and our own socket, so that a system munged is not disturbed.
  [[ -f $D/munge/munge.key ]] || { dd if=/dev/urandom bs=1 count=1024 of="$D/munge/munge.key" status=none; }
  chmod 400 "$D/munge/munge.key"
  chmod 700 "$D/munge"
  munged --force --key-file="$D/munge/munge.key" --socket="$D/munge/munge.socket" \
    --pid-file="$D/munged.pid" --log-file="$D/munged.log" --seed-file="$D/munge/munge.seed"

  local cpus mem
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ {printf "%d", $2 / 1024 * 0.8}' /proc/meminfo)
  cat > "$CONF" <<CONF
# Written by tools/ci/slurm_cluster.sh: one node (this machine), one partition.
ClusterName=augplan-ci
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
AuthInfo=socket=$D/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=60
KillWait=5
MaxArraySize=10001
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$CONF
  slurmctld -f "$CONF" -c || { echo "slurm_cluster: slurmctld did not start" >&2; log_tail; exit 1; }
  slurmd -f "$CONF" -N localhost || { echo "slurm_cluster: slurmd did not start" >&2; log_tail; exit 1; }

  local state=""
  for _ in $(seq $((WAIT_S * 2))); do
    state=$(sinfo -h -N -n localhost -o %t 2>/dev/null || true)
    [[ $state == idle ]] && break
    sleep 0.5
  done
  if [[ $state != idle ]]; then
    echo "slurm_cluster: node not idle after ${WAIT_S} s (state: '${state:-no answer}')" >&2
    sinfo -N -l >&2 || true
    log_tail
    exit 1
  fi
  echo "slurm_cluster: up ($cpus CPUs, ${mem} MB); use: export SLURM_CONF=$CONF"
}

case ${1:-} in
  start) start ;;
  stop) stop ;;
  *) echo "usage: bash tools/ci/slurm_cluster.sh start|stop" >&2; exit 2 ;;
esac

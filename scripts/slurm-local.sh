#!/usr/bin/env bash
# A one-node Slurm on this machine for the farm test (../shared/reference/farm.md):
#   scripts/slurm-local.sh start   munge, slurmctld and slurmd as root; waits for the node
#   scripts/slurm-local.sh stop    stops them by their pid files
#   scripts/slurm-local.sh env     prints the SLURM_CONF line for sbatch/squeue/sinfo
# Its configuration and state live in $GLINT_SLURM_DIR (default /tmp/glint-slurm); nothing
# is written under /etc except munge's key when there is none. Exit 77 (ctest's skip code)
# with the reason when Slurm cannot start here: not root, or slurm-wlm/munge not installed.
set -euo pipefail

dir=${GLINT_SLURM_DIR:-/tmp/glint-slurm}
conf=$dir/slurm.conf
# Seconds to wait for the node to come up (farm.md: ~3 s on this kind of machine).
readonly kStartTimeout=30

skip() {
  echo "slurm-local: cannot start Slurm here: $*" >&2
  exit 77
}

stop_pidfile() {
  local f=$1
  if [ -s "$f" ]; then
    local pid
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    rm -f "$f"
  fi
}

start() {
  [ "$(id -u)" -eq 0 ] || skip "it needs root (munged and slurmd run as root in this setup)"
  for tool in munged munge unmunge slurmctld slurmd sbatch squeue sinfo; do
    command -v "$tool" >/dev/null || skip "$tool is missing (apt-get install slurm-wlm munge)"
  done
  mkdir -p "$dir"/state "$dir"/spool "$dir"/log "$dir"/munge
  chown munge: "$dir"/munge 2>/dev/null || true
  if [ ! -s /etc/munge/munge.key ]; then
    mkdir -p /etc/munge
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    chown munge: /etc/munge/munge.key
    chmod 400 /etc/munge/munge.key
  fi
  if ! [ -s "$dir/munged.pid" ] || ! kill -0 "$(cat "$dir/munged.pid")" 2>/dev/null; then
    munged --force --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
      --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" ||
      skip "munged did not start (see $dir/log/munged.log)"
  fi
  munge --socket="$dir/munge/munge.socket" -n | unmunge --socket="$dir/munge/munge.socket" |
    grep -q Success || skip "munge -n | unmunge does not say Success"

  local host cpus mem
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.8) }' /proc/meminfo)
  cat >"$conf" <<CONF
ClusterName=local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$conf
  slurmctld -f "$conf" || skip "slurmctld did not start (see $dir/log/slurmctld.log)"
  slurmd -f "$conf" || skip "slurmd did not start (see $dir/log/slurmd.log)"
  for _ in $(seq $((kStartTimeout * 2))); do
    if sinfo -h -o %T 2>/dev/null | grep -q idle; then
      echo "slurm-local: node $host idle; export SLURM_CONF=$conf"
      return 0
    fi
    sleep 0.5
  done
  skip "the node did not become idle within ${kStartTimeout} s (see $dir/log/)"
}

stop() {
  stop_pidfile "$dir/slurmd.pid"
  stop_pidfile "$dir/slurmctld.pid"
  stop_pidfile "$dir/munged.pid"
}

case ${1:-start} in
  start) start ;;
  stop) stop ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) echo "usage: $0 start|stop|env" >&2; exit 2 ;;
esac

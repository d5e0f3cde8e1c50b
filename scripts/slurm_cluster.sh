#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the sweeps' cluster engine and its CI
# test: munged, slurmctld and slurmd as root, everything (keys, configuration, state,
# logs, sockets) in one temporary folder, the node with this machine's CPUs and memory.
#   eval "$(bash scripts/slurm_cluster.sh start)"   # prints export SLURM_CONF=... MMC_SLURM_DIR=...
#   bash scripts/slurm_cluster.sh stop "$MMC_SLURM_DIR"   # stops the daemons it started
# Needs root and Debian's slurm-wlm and munge (scripts/setup.sh).
set -euo pipefail

start() {
  [[ $(id -u) -eq 0 ]] || { echo "slurm_cluster.sh: the daemons run as root" >&2; exit 2; }
  local dir host cpus mem_mb
  dir=$(mktemp -d /tmp/mmc-slurm.XXXXXX)
  chmod 755 "$dir"
  host=$(hostname -s)
  cpus=$(nproc)
  mem_mb=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10))
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
  chmod 700 "$dir/munge"

  # munge: its own key and socket, so that nothing of the machine's is touched
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed"

  cat > "$dir/slurm.conf" <<EOF
ClusterName=mmc
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
SlurmctldPort=$((20000 + RANDOM % 20000))
SlurmdPort=$((40000 + RANDOM % 20000))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MaxArraySize=10001
MpiDefault=none
NodeName=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$dir/slurm.conf"
  slurmd -f "$dir/slurm.conf"
  # up when the node takes jobs
  for _ in $(seq 100); do
    if sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then
      echo "export SLURM_CONF=$dir/slurm.conf MMC_SLURM_DIR=$dir"
      return 0
    fi
    sleep 0.2
  done
  echo "slurm_cluster.sh: the node did not come up; logs in $dir/log" >&2
  stop "$dir"
  exit 1
}

stop() {
  local dir=$1 pid
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [[ -s $f ]] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  rm -rf "$dir"
}

case ${1:-} in
  start) start ;;
  stop) [[ -n ${2:-} && -d $2 ]] || { echo "usage: slurm_cluster.sh stop DIR" >&2; exit 2; }; stop "$2" ;;
  *) echo "usage: slurm_cluster.sh start | stop DIR" >&2; exit 2 ;;
esac

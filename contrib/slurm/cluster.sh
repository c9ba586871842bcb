#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for trying the array jobs of contrib/slurm/ and for
# the project's live SLURM test (tests/slurm/run.sh). Everything lives in DIR: the munge key and
# socket, slurm.conf, the controller's state, the logs. Nothing outside DIR is changed.
#   contrib/slurm/cluster.sh start DIR   start munged, slurmctld and slurmd; print the env to use
#   contrib/slurm/cluster.sh stop DIR    stop them (the state stays in DIR)
# Then: export SLURM_CONF=DIR/slurm.conf, and sbatch / squeue / scontrol work against it.
# Needs Debian's slurm-wlm and munge (scripts/setup.sh installs them).
set -euo pipefail
usage() { echo "usage: contrib/slurm/cluster.sh start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
cmd=$1
mkdir -p "$2"
dir=$(cd "$2" && pwd)
conf="$dir/slurm.conf"

# A free TCP port on localhost (the kernel picks it; two clusters never collide).
free_port() { /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

stop() {
  for p in slurmd slurmctld munged; do
    f="$dir/$p.pid"
    [ -f "$f" ] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$f"
  done
}

case "$cmd" in
  stop) stop; exit 0 ;;
  start) ;;
  *) usage ;;
esac

for b in munged slurmctld slurmd sbatch; do
  command -v "$b" >/dev/null || { echo "cluster.sh: $b not found: run scripts/setup.sh (slurm-wlm, munge)" >&2; exit 2; }
done
stop
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
chmod 700 "$dir/munge"
[ -f "$dir/munge/key" ] || { head -c 1024 /dev/urandom >"$dir/munge/key"; chmod 400 "$dir/munge/key"; }
munged --key-file="$dir/munge/key" --socket="$dir/munge/sock" --pid-file="$dir/munged.pid" \
  --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed" --force
user=$(id -un)
node=$(hostname -s)
cpus=$(nproc)
cat >"$conf" <<CONF
# Written by contrib/slurm/cluster.sh: a one-node cluster in $dir.
ClusterName=exactgrasp
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$dir/munge/sock
CredType=cred/munge
SlurmUser=$user
SlurmdUser=$user
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Schedule at once (a test cluster: the defaults wait up to a minute for pending and dependent jobs).
SchedulerParameters=sched_interval=1,bf_interval=1
MessageTimeout=30
JobRequeue=1
KillWait=10
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
PlugStackConfig=/dev/null
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
slurmctld -i
slurmd
for _ in $(seq 100); do
  if sinfo -h -o %t 2>/dev/null | grep -qx idle; then
    echo "export SLURM_CONF=$conf"
    exit 0
  fi
  sleep 0.2
done
echo "cluster.sh: the node did not come up in 20 s; logs in $dir/log" >&2
tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
stop
exit 1

#!/usr/bin/env bash
# A single-node Slurm for the tests: munge, slurmctld and slurmd as plain
# background processes (no systemd), every file under one work folder.
#
#   scripts/slurm.sh up DIR     install the Debian packages if missing, start, wait until idle;
#                               prints the line to source: export SLURM_CONF=DIR/slurm.conf ...
#   scripts/slurm.sh down DIR   stop the three daemons (by their pid files)
#
# MAX_ARRAY_SIZE (default 4) sets the cluster's MaxArraySize, small so that
# the tests exercise the splitting of large arrays.
set -euo pipefail

cmd=${1:?usage: slurm.sh up|down DIR}
work=${2:?usage: slurm.sh up|down DIR}

stop() {
    for p in slurmd slurmctld munged; do
        if [ -f "$work/$p.pid" ]; then
            kill "$(cat "$work/$p.pid")" 2>/dev/null || true
        fi
    done
    sleep 1
    for p in slurmd slurmctld munged; do
        if [ -f "$work/$p.pid" ]; then
            kill -9 "$(cat "$work/$p.pid")" 2>/dev/null || true
            rm -f "$work/$p.pid"
        fi
    done
}

if [ "$cmd" = down ]; then
    stop
    exit 0
fi
[ "$cmd" = up ] || { echo "usage: slurm.sh up|down DIR" >&2; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
    echo "slurm.sh: installing slurmctld slurmd slurm-client munge (Debian)" >&2
    if [ "$(id -u)" != 0 ]; then
        echo "slurm.sh: the packages are missing and this is not root: install them" >&2
        exit 1
    fi
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        slurmctld slurmd slurm-client munge >/dev/null
fi

mkdir -p "$work"
work=$(cd "$work" && pwd)
stop
# A fresh cluster each time: no jobs or state of an earlier one.
rm -rf "$work/spool" "$work/log"
mkdir -p "$work/munge" "$work/spool/ctld" "$work/spool/d" "$work/log"
chmod 700 "$work/munge"
key="$work/munge/munge.key"
[ -f "$key" ] || mungekey --create --keyfile="$key" >/dev/null 2>&1 || \
    dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
chmod 600 "$key"
socket="$work/munge/munge.socket"
munged --force -S "$socket" --key-file="$key" --log-file="$work/log/munged.log" \
    --pid-file="$work/munged.pid" --seed-file="$work/munge/seed"

plugins=$(dirname "$(find /usr/lib -name 'select_cons_tres.so' -path '*slurm*' | head -1)")
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 512 ))
cat > "$work/slurm.conf" <<CONF
ClusterName=aeroflutter-test
SlurmctldHost=localhost(127.0.0.1)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
PluginDir=$plugins
StateSaveLocation=$work/spool/ctld
SlurmdSpoolDir=$work/spool/d
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=6917
SlurmdPort=6918
MaxArraySize=${MAX_ARRAY_SIZE:-4}
SchedulerType=sched/backfill
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
for _ in $(seq 1 60); do
    state=$(sinfo -h -o %T 2>/dev/null || true)
    if [ "$state" = idle ]; then
        echo "export SLURM_CONF=$SLURM_CONF"
        exit 0
    fi
    sleep 0.5
done
echo "slurm.sh: the node did not come up (state: ${state:-none}); logs in $work/log" >&2
stop
exit 1

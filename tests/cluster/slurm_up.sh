#!/usr/bin/env bash
# Starts a one-node Slurm (munged, slurmctld, slurmd) without systemd, for the cluster test
# and for trying the job script by hand:
#   bash tests/cluster/slurm_up.sh DIR [PORT]      then   source DIR/slurm.env   (SLURM_CONF)
#   bash tests/cluster/slurm_down.sh DIR            stops the three daemons by their PIDs
# Everything lives in DIR: the munge key and socket, slurm.conf, state, spool, logs and
# the daemons' PIDs (DIR/*.pid), so nothing outside it is touched and several instances
# (on different PORTs, default 6817 and PORT+1) do not meet. Needs root (slurmd runs jobs
# as their user) and the Debian packages slurmctld slurmd slurm-client munge.
# Exit status 0: the node is idle and takes jobs; 77: Slurm cannot run here (the reason is
# printed; the test turns it into a skip); 1: it should have started and did not.
set -uo pipefail

dir=${1:?usage: slurm_up.sh DIR [PORT]}
port=${2:-6817}
cannot() { echo "slurm_up: $*" >&2; exit 77; }
fail() { echo "slurm_up: $*" >&2; for f in "$dir"/*.log; do [[ -f $f ]] && { echo "--- $f" >&2; tail -n 20 "$f" >&2; }; done; exit 1; }

[[ $(id -u) == 0 ]] || cannot "not root, and slurmd must run as root to start jobs."
for exe in munged slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
    command -v "$exe" >/dev/null 2>&1 || [[ -x /usr/sbin/$exe ]] || cannot "'$exe' is not installed (apt-get install slurmctld slurmd slurm-client munge)."
done
id munge >/dev/null 2>&1 || cannot "there is no 'munge' user (the munge package creates it)."
export PATH=$PATH:/usr/sbin

mkdir -p "$dir" && dir=$(cd "$dir" && pwd -P)
mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
# munged refuses a key or socket folder others can write to, and runs as its own user.
chown munge:munge "$dir/munge" && chmod 0700 "$dir/munge"
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chown munge:munge "$dir/munge/munge.key" && chmod 0400 "$dir/munge/munge.key"
socket=$dir/munge/munge.socket
# The socket folder must be reachable by the clients (root here) but not writable by others.
chmod 0755 "$dir/munge"
runuser -u munge -- munged --key-file="$dir/munge/munge.key" --socket="$socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" || fail "munged did not start."
for _ in $(seq 50); do [[ -S $socket ]] && break; sleep 0.1; done
[[ -S $socket ]] || fail "munged made no socket at $socket."
cp "$dir/munge/munged.pid" "$dir/munged.pid"

node=$(hostname -s)
cat >"$dir/slurm.conf" <<CONF
# One node, no accounting, no cgroups: what a container without systemd can run.
ClusterName=candide
SlurmctldHost=$node
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pidfile
SlurmdPidFile=$dir/slurmd.pidfile
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=2
MinJobAge=600
NodeName=$node CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
echo "export SLURM_CONF=$dir/slurm.conf PATH=\$PATH:/usr/sbin" >"$dir/slurm.env"
export SLURM_CONF=$dir/slurm.conf

slurmctld -D -i -f "$SLURM_CONF" >>"$dir/slurmctld.out" 2>&1 &
echo $! >"$dir/slurmctld.pid"
slurmd -D -f "$SLURM_CONF" >>"$dir/slurmd.out" 2>&1 &
echo $! >"$dir/slurmd.pid"

# Bounded wait for the node to take jobs (about 15 s here).
for _ in $(seq 120); do
    state=$(sinfo -h -N -o '%T' 2>/dev/null | head -n1)
    [[ $state == idle ]] && { echo "slurm_up: node $node idle (SLURM_CONF=$SLURM_CONF)"; exit 0; }
    for d in slurmctld slurmd; do
        kill -0 "$(cat "$dir/$d.pid")" 2>/dev/null || fail "$d exited while starting."
    done
    sleep 0.5
done
fail "the node did not become idle within 60 s (last state '${state:-none}')."

#!/usr/bin/env bash
# Stops what slurm_up.sh DIR started, by the PIDs it kept (never by name: other Slurm or
# munge daemons on the machine are not ours). Safe to run twice or after a failed start.
set -u
dir=${1:?usage: slurm_down.sh DIR}
for d in slurmd slurmctld munged; do
    f=$dir/$d.pid
    [[ -f $f ]] || continue
    pid=$(cat "$f")
    if kill -0 "$pid" 2>/dev/null; then
        kill -TERM "$pid" 2>/dev/null
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
    fi
    rm -f "$f"
done
exit 0

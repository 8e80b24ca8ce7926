#!/bin/bash
# A corpus tracked as a Slurm job array: each array task runs `candide track --list` on its
# share of the list (entries I, I+N, I+2N, … for task I of N), one CPU each, writing
# OUT/STEM.csv and PROJ/STEM.json. Re-submitting the same array skips what finished and
# resumes each part-saved project from its last save (README, "A corpus on a Slurm cluster").
#
#   sbatch --array=0-9 assets/cluster/track_array.sbatch VIDEOS.txt OUT/ PROJ/ [track options…]
#
# Track options default to --detect; give e.g. --frames 0:500 --method aam --model-dir M/.
# Environment: CANDIDE (the binary, default `candide` on PATH), CANDIDE_MODEL (the .wfm).
#SBATCH --job-name=candide-track
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=candide-track_%A_%a.out
set -euo pipefail

list=${1:?usage: sbatch --array=0-N assets/cluster/track_array.sbatch VIDEOS.txt OUT/ PROJ/ [track options]}
out=${2:?give the folder for the per-frame CSVs}
proj=${3:?give the folder for the projects}
shift 3
[[ $# -gt 0 ]] || set -- --detect

candide=${CANDIDE:-candide}
model=()
[[ -n ${CANDIDE_MODEL:-} ]] && model=(--model "$CANDIDE_MODEL")
# One CPU per task: keep OpenCV's and OpenMP's pools to what Slurm gave.
cpus=${SLURM_CPUS_PER_TASK:-1}
export OPENCV_FOR_THREADS_NUM=$cpus OMP_NUM_THREADS=$cpus

# The task number comes from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT; the exit status
# is 1 when any video of this task failed (each failure is one line in the task's log).
exec "$candide" track --list "$list" -o "$out" --project "$proj" --save-every "${SAVE_EVERY:-100}" \
    --jobs "$cpus" "${model[@]}" "$@"

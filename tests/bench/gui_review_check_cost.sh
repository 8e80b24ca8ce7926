#!/usr/bin/env bash
# The review check inside the GUI's propagation: the headless GUI (OSMesa) Auto-fits
# franck.mp4 frame 0 and saves the project (gui_review_check_cost_setup.json); the project's
# range is set to FRAMES frames; then, REPS times, the GUI opens it and propagates with the
# check every 25 (the GUI's period; gui_review_check_cost.json). From each run's frame_times.csv: the job's wall time (the UI frames drawn while
# it ran) per tracked frame; from its project: the frames checked (those with a review
# distance). The status line of after_run.png states the job's own figure ("review checks:
# C, X ms each"). Medians over the runs.
#
#   bash tests/bench/gui_review_check_cost.sh BUILD_DIR [REPS] [FRAMES]
set -euo pipefail
build=${1:?usage: gui_review_check_cost.sh BUILD_DIR [REPS] [FRAMES]}
reps=${2:-3}
span=${3:-500}
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export LP_NUM_THREADS=${LP_NUM_THREADS:-1} GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
: > "$work/per_frame"; : > "$work/checks"
env -u DISPLAY "$build/candide" gui "$here/assets/media/franck.mp4" --headless \
  --script "$here/tests/bench/gui_review_check_cost_setup.json" --out "$work/setup" > "$work/setup.log" 2>&1
sed -i "s/\"range_frames\": [0-9]*/\"range_frames\": $span/" "$work/setup/start.json"
grep -q "\"range_frames\": $span" "$work/setup/start.json" || { echo "gui_review_check_cost.sh: the project has no range to set." >&2; exit 1; }
for i in $(seq "$reps"); do
  out="$work/run$i"
  mkdir -p "$out"
  cp "$work/setup/start.json" "$out/start.json"
  env -u DISPLAY "$build/candide" gui "$out/start.json" --headless \
    --script "$here/tests/bench/gui_review_check_cost.json" --out "$out" > "$out.log" 2>&1
  # The job's wall time: the UI frames drawn while it ran; the frames it tracked: the project's.
  awk -F, 'NR > 1 && $3 == 1 {ms += $2} END {print ms}' "$out/frame_times.csv" > "$out.ms"
  frames=$(grep -o '"frame": *[0-9]*' "$out/project.json" | wc -l)
  checks=$(grep -o '"review": *[0-9.eE+-]*' "$out/project.json" | wc -l)
  echo "$(cat "$out.ms") $frames" | awk '{print $1 / ($2 - 1)}' >> "$work/per_frame"
  echo "$checks" >> "$work/checks"
  [ "$i" = "$reps" ] && cp "$out/after_run.png" "${KEEP_SCREENSHOT:-/tmp/gui_review_check_cost.png}"
done
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
echo "GUI propagation of franck.mp4 frames 0–$span, $reps runs, load $(cut -d' ' -f1-3 /proc/loadavg):"
echo "  job wall time per tracked frame (median): $(median < "$work/per_frame") ms"
echo "  frames with a review distance (the start's and every 25th): $(median < "$work/checks")"
echo "  the job's own per-check figure is on the status line of ${KEEP_SCREENSHOT:-/tmp/gui_review_check_cost.png}"

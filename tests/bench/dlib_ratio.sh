#!/usr/bin/env bash
# Ours against dlib's 68-point tracker, whole process (issue 26): for each video, REPS rounds,
# each round running dlib's tracker (build/tests/candide_dlib_tracker: HOG detection and the
# shape predictor on every frame) and then `candide track VIDEO --detect --method M` for each
# adapter, so every figure of a round shares that round's load. CPU seconds are user + system
# of the whole process (/usr/bin/time), the medians over the rounds; the ratio is dlib's
# median over ours. Also, per video:
#   start         `track --detect --frames 0:1`: the start alone (model loads, detection,
#                 landmark fit, first frame's review distance), CPU s;
#   review check  CPU ms per check: the AAM track with the default check every 25 frames
#                 against the same track with --review-every 0, over the checks it ran (the
#                 AAM is the cheapest track, so the difference stands out most), and the
#                 track's own wall ms per check.
#
#   bash tests/bench/dlib_ratio.sh BUILD_DIR [REPS] [VIDEO …]
#   default: 3 rounds of assets/media/cap13_edit2.mp4 and assets/media/franck.mp4 (all frames)
#   METHODS="aam exhaustive" … to time only some adapters
set -euo pipefail
build=${1:?usage: dlib_ratio.sh BUILD_DIR [REPS] [VIDEO …]}
reps=${2:-3}
shift $(( $# < 2 ? $# : 2 ))
here=$(cd "$(dirname "$0")/../.." && pwd)
videos=("$@")
[ ${#videos[@]} -gt 0 ] || videos=("$here/assets/media/cap13_edit2.mp4" "$here/assets/media/franck.mp4")
read -r -a methods <<< "${METHODS:-exhaustive decoupled aam}"
candide="$build/candide"
dlib="$build/tests/candide_dlib_tracker"
[ -x "$candide" ] || { echo "dlib_ratio.sh: no candide binary in '$build'." >&2; exit 1; }
[ -x "$dlib" ] || { echo "dlib_ratio.sh: no tests/candide_dlib_tracker in '$build' (CANDIDE_BUILD_BENCHMARKS)." >&2; exit 1; }
for v in "${videos[@]}"; do [ -f "$v" ] || { echo "dlib_ratio.sh: the video '$v' is missing." >&2; exit 1; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
# Runs a command, appends its user + system CPU seconds to the file $1; its output goes to $work/out.
timed() {
  local into=$1; shift
  /usr/bin/time -f "%U %S" -o "$work/time" "$@" > "$work/out" 2>&1 || { cat "$work/out" >&2; exit 1; }
  awk '{print $1 + $2}' "$work/time" >> "$into"
}
checks_of() { grep -o 'review checks: [0-9]*, [0-9.]* ms each' "$work/out" | awk '{print $3 + 0, $4 + 0}' || echo "0 0"; }

echo "load $(cut -d' ' -f1-3 /proc/loadavg), $reps rounds; CPU s = user + system, medians"
for video in "${videos[@]}"; do
  name=$(basename "$video")
  tag=$(echo "$name" | tr -c 'A-Za-z0-9\n' _)
  for r in $(seq "$reps"); do
    timed "$work/$tag.dlib" "$dlib" "$video"
    frames=$(grep -o 'frames [0-9]*' "$work/out" | awk '{print $2}')
    faces=$(grep -o 'faces [0-9]*' "$work/out" | awk '{print $2}')
    for m in "${methods[@]}"; do
      timed "$work/$tag.$m" "$candide" track "$video" --detect --method "$m" -o "$work/t.csv"
      [ "$m" = aam ] && checks_of >> "$work/$tag.checks"
    done
    timed "$work/$tag.start" "$candide" track "$video" --detect --frames 0:1 -o "$work/s.csv"
    timed "$work/$tag.nocheck" "$candide" track "$video" --detect --method aam --review-every 0 -o "$work/t.csv"
  done
  d=$(median < "$work/$tag.dlib")
  echo
  echo "$name: $frames frames, dlib found a face in $faces"
  echo
  echo "| adapter | candide CPU s | dlib CPU s | dlib ÷ candide |"
  echo "| --- | --- | --- | --- |"
  for m in "${methods[@]}"; do
    c=$(median < "$work/$tag.$m")
    printf "| %s | %.2f | %.2f | %.1f× |\n" "$m" "$c" "$d" "$(echo "$d $c" | awk '{print $1 / $2}')"
  done
  printf "| start alone (--frames 0:1) | %.2f | | |\n" "$(median < "$work/$tag.start")"
  if [ -f "$work/$tag.aam" ]; then
    n=$(awk '{print $1}' "$work/$tag.checks" | median)
    wall=$(awk '{print $2}' "$work/$tag.checks" | median)
    with=$(median < "$work/$tag.aam"); without=$(median < "$work/$tag.nocheck")
    printf "\nreview checks (aam track): %d, CPU %.1f ms each against --review-every 0 (%.2f s against %.2f s), track's own wall %.1f ms each\n" \
      "$n" "$(echo "$with $without $n" | awk '{print ($3 > 0) ? 1000 * ($1 - $2) / $3 : 0}')" "$with" "$without" "$wall"
  fi
done

#!/usr/bin/env bash
# What the review check (README, "`track`: lost frames, review, outputs"; figures in tests/bench/RESULTS.md) costs a tracked frame: the whole
# `candide track` process on franck.mp4, timed from outside, per frame, as the median of
# REPS runs of each setting:
#   baseline   the start before the landmark detector (--detector haar), no review check
#   dlib N=0   the landmark start, no review check
#   dlib N=…   the landmark start with the review check every N frames
# Both wall and CPU time (user + system) are given: on a shared machine the wall time
# mostly measures the other processes, the CPU time what the track itself did. The ratios
# are against the baseline; the per-check figures are track's own ("review checks: C, X ms
# each", wall time inside the detector).
#
#   bash tests/bench/review_check_cost.sh BUILD_DIR [FRAMES] [REPS] [N …]
#   e.g. bash tests/bench/review_check_cost.sh build 0:1000 3 10 25 50
set -euo pipefail
build=${1:?usage: review_check_cost.sh BUILD_DIR [FRAMES] [REPS] [N …]}
frames=${2:-0:1000}
reps=${3:-3}
shift $(( $# < 3 ? $# : 3 ))
periods=("$@")
[ ${#periods[@]} -gt 0 ] || periods=(10 25 50)
here=$(cd "$(dirname "$0")/../.." && pwd)
candide="$build/candide"
video="$here/assets/media/franck.mp4"
[ -x "$candide" ] || { echo "review_check_cost.sh: no candide binary in '$build'." >&2; exit 1; }
[ -f "$video" ] || { echo "review_check_cost.sh: the sample video '$video' is missing." >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
count=$(( ${frames#*:} - ${frames%%:*} ))

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

# One setting: prints "wall_ms_per_frame cpu_ms_per_frame checks ms_per_check" (medians).
measure() {
  : > "$work/w"; : > "$work/c"; : > "$work/n"; : > "$work/m"
  for _ in $(seq "$reps"); do
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$candide" track "$video" --frames "$frames" -o "$work/t.csv" "$@" \
      > "$work/out" 2>&1
    read -r wall user sys < "$work/time"
    echo "$wall $count" | awk '{print 1000 * $1 / $2}' >> "$work/w"
    echo "$user $sys $count" | awk '{print 1000 * ($1 + $2) / $3}' >> "$work/c"
    line=$(grep -o 'review checks: [0-9]*, [0-9.]* ms each' "$work/out" || echo "review checks: 0, 0 ms each")
    echo "$line" | awk '{print $3 + 0}' >> "$work/n"
    echo "$line" | awk '{print $4 + 0}' >> "$work/m"
  done
  echo "$(median < "$work/w") $(median < "$work/c") $(median < "$work/n") $(median < "$work/m")"
}

echo "franck.mp4 frames $frames ($count frames), $reps runs each, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| setting | wall ms per frame | CPU ms per frame | CPU ratio to baseline | review checks | wall ms per check (track's own) | CPU ms per check (against no check) |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
read -r bw bc _ _ < <(measure --detect --detector haar --review-every 0)
printf "| baseline: Haar start, no review check | %.2f | %.2f | 1.00 | 0 | | |\n" "$bw" "$bc"
read -r zw zc _ _ < <(measure --detect --review-every 0)
printf "| landmark start, no review check | %.2f | %.2f | %.2f | 0 | | |\n" "$zw" "$zc" "$(echo "$zc $bc" | awk '{print $1 / $2}')"
row() {
  local name=$1; shift
  read -r w c n m < <(measure "$@")
  printf "| %s | %.2f | %.2f | %.2f | %d | %.1f | %.1f |\n" "$name" "$w" "$c" "$(echo "$c $bc" | awk '{print $1 / $2}')" "$n" "$m" \
    "$(echo "$c $zc $count $n" | awk '{print ($4 > 0) ? ($1 - $2) * $3 / $4 : 0}')"
}
for n in "${periods[@]}"; do row "landmark start, review every $n" --detect --review-every "$n"; done

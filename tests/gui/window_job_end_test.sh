#!/usr/bin/env bash
# The end of a background job shows in a real window without a person touching it. A window
# sleeps when nothing changes, and a job's outcome is read part-way through a frame: the export
# was collected after the status line had been drawn, so the window went to sleep showing
# "Exporting to …" over a finished export until the mouse moved. Here: `candide gui` on a
# video under Xvfb, Auto-fit, File → Export… → Export; once the set is written and the window
# has gone quiet, its pixels must be the ones it shows after one more redraw (a 1-pixel mouse
# move over the status line, which changes nothing drawn).
#   window_job_end_test.sh CANDIDE MEDIA WORK_DIR
# Needs xvfb and xdotool (Debian packages, installed by .ci/setup) and python3.
set -euo pipefail
candide=$(realpath "${1:?usage: window_job_end_test.sh CANDIDE MEDIA WORK_DIR}")
media=${2:?}
work=${3:?}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work/videos"
fail() { echo "FAIL: $*" >&2; [[ -f $work/gui.log ]] && sed 's/^/  gui: /' "$work/gui.log" >&2; exit 1; }
for tool in Xvfb xdotool python3; do command -v "$tool" >/dev/null || fail "$tool is not installed"; done
probe() { python3 "$here/x11_probe.py" "$@"; }
ln -s "$(realpath "$media")" "$work/videos/clip.mp4"

source "$here/window_display.sh"
start_display
HOME=$work XDG_CONFIG_HOME=$work/config "$candide" gui "$work/videos/clip.mp4" \
  --size 1280x800 --frame-times "$work/times.csv" --autosave-seconds 600 >"$work/gui.log" 2>&1 &
gui=$!
find_window
status_line=(600 788)  # where find_window left the mouse
step() { kill -0 "$gui" 2>/dev/null || fail "the window quit before step '$1'"; }
source "$here/window_settle.sh"
settle

step "Auto-fit"
xdotool mousemove --window "$win" 40 38 click 1  # the toolbar's first button
sleep 1
settle
step "File → Export…"
# The File menu of a fresh home lists one recent file (this video), so Export… is its sixth
# row; the dialog opens centred, its Export button at its bottom left.
xdotool mousemove --window "$win" 22 11 click 1
settle
xdotool mousemove --window "$win" 40 195 click 1
settle
step "Export"
xdotool mousemove --window "$win" 338 520 click 1
xdotool mousemove --window "$win" "${status_line[@]}"
# Up to 2 minutes: on a loaded machine (three builds beside it) this export once took 38 s.
for _ in $(seq 600); do [[ -e $work/videos/clip_set/index.csv ]] && break; sleep 0.2; done
[[ -e $work/videos/clip_set/index.csv ]] || fail "the export wrote no $work/videos/clip_set/index.csv (did the clicks miss the menu or the dialog?)"
settle
probe shot "$work/idle.ppm"
drawn=$(wc -l <"$work/times.csv")
xdotool mousemove --window "$win" $((status_line[0] + 1)) "${status_line[1]}"
settle
(($(wc -l <"$work/times.csv") > drawn)) || fail "the window drew nothing after the mouse moved"
probe shot "$work/redrawn.ppm"
cmp -s "$work/idle.ppm" "$work/redrawn.ppm" ||
  fail "the idle window did not show the export's end: a redraw changed $(probe menu-bottom "$work/idle.ppm" "$work/redrawn.ppm" 0 1280 || echo '?') (its lowest differing row)"
step "the end (the window must still be up)"
echo "PASS: the window showed the export's end without being touched"

#!/usr/bin/env bash
# The first save in a real window: `candide gui` started in one folder on a video in another,
# an Auto-fit, then Ctrl+S. The project was once written into the working directory without
# asking; now the Save As prompt proposes a place beside the video, its path field has the
# keyboard, and Enter writes there (and nothing into the working directory).
#   window_save_test.sh CANDIDE MEDIA WORK_DIR
# Needs xvfb and xdotool (Debian packages, installed by .ci/setup) and python3.
set -euo pipefail
candide=$(realpath "${1:?usage: window_save_test.sh CANDIDE MEDIA WORK_DIR}")
media=${2:?}
work=${3:?}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work/videos" "$work/started_here"
fail() { echo "FAIL: $*" >&2; [[ -f $work/gui.log ]] && sed 's/^/  gui: /' "$work/gui.log" >&2; exit 1; }
for tool in Xvfb xdotool python3; do command -v "$tool" >/dev/null || fail "$tool is not installed"; done
ln -s "$(realpath "$media")" "$work/videos/clip.mp4"

source "$here/window_display.sh"
start_display
(cd "$work/started_here" && HOME=$work XDG_CONFIG_HOME=$work/config exec "$candide" gui "$work/videos/clip.mp4" \
  --size 1280x800 --frame-times "$work/times.csv" --autosave-seconds 600 >"$work/gui.log" 2>&1) &
gui=$!
find_window
step() { kill -0 "$gui" 2>/dev/null || fail "the window quit before step '$1'"; }
source "$here/window_settle.sh"
settle

step "Auto-fit"
# The toolbar's first button, Auto-fit, under the menu bar (app/gui/gui_layout.h).
xdotool mousemove --window "$win" 40 38 click 1
sleep 1
settle
step "Ctrl+S"
xdotool key ctrl+s
settle
[[ -n ${SHOTS:-} ]] && import -window root "$SHOTS/save_as.png"
[[ -e $work/videos/clip.candide.json ]] && fail "Ctrl+S wrote the project without asking where"
step "Enter"
xdotool key Return
for _ in $(seq 50); do [[ -e $work/videos/clip.candide.json ]] && break; sleep 0.2; done
[[ -e $work/videos/clip.candide.json ]] || fail "Enter in the Save As prompt did not write the project beside the video"
[[ -z $(ls -A "$work/started_here") ]] || fail "the save wrote into the working directory: $(ls "$work/started_here")"
python3 -c "import json,sys; f=json.load(open(sys.argv[1]))['frames']; sys.exit(0 if len(f)==1 else 1)" \
  "$work/videos/clip.candide.json" || fail "the project beside the video does not hold the auto-fitted frame"
step "the end (the window must still be up)"
echo "PASS: the first save asked, proposed $work/videos/clip.candide.json and wrote there"

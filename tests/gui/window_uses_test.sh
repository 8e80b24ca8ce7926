#!/usr/bin/env bash
# Uses of the GUI the way a person makes them: a real GLFW window under Xvfb, `candide gui` on a
# franck.mp4 project whose frame 0 is fitted, the mouse and keys sent by xdotool (XTEST). What
# happened is read from the project the window saves (its vertices through `candide export
# --format pts`, the engine's projection of the saved fit), and only where nothing but the
# screen can tell (is the prompt up?) from the X server's pixels (x11_probe.py).
#   a. drag the outer eye corner down with the mouse, then Ctrl+S: frame 0 is a key, the corner
#      its one pin, moved toward the cursor, and the face beyond a third of its width still;
#   b. Ctrl+Z, Ctrl+S: frame 0's fit, status and pins as before the drag;
#   d. drag again, then a quick K tap: still a key (K marks, never unmarks); Shift+K unmarks;
#   e. drag the chin and let go while the mouse still moves: it ends at the cursor;
#   c. Shift+K, unsaved: File → Quit leaves the window up behind the Save/Discard/Cancel
#      prompt, and the window goes quiet; Cancel keeps it running; closing the window (the
#      WM_DELETE_WINDOW request a window manager sends for the close button) asks again, and
#      Save writes the unsaved change and quits.
# Where the vertex is on screen: the saved fit's vertices and the frame view's transform
# (window_uses_check.py, from app/gui/gui_layout.h and view_transform.cpp); the saved pins
# then prove the press took that vertex, so a layout change fails here, never passes wrongly.
#   window_uses_test.sh CANDIDE MEDIA WORK_DIR
# Needs xvfb and xdotool (Debian packages, installed by .ci/setup) and python3.
set -euo pipefail
candide=${1:?usage: window_uses_test.sh CANDIDE MEDIA WORK_DIR}
media=${2:?}
work=${3:?}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; [[ -n ${DISPLAY:-} ]] && probe shot "$work/failed.ppm" 2>/dev/null; [[ -f $work/gui.log ]] && sed 's/^/  gui: /' "$work/gui.log" >&2; exit 1; }
for tool in Xvfb xdotool python3; do command -v "$tool" >/dev/null || fail "$tool is not installed"; done
check() { python3 "$here/window_uses_check.py" "$@" || fail "see above"; }
probe() { python3 "$here/x11_probe.py" "$@"; }
# As a headless script (headless_runner.cpp): the window may quit only at the last step (the
# prompt's Save); one that quits before a step fails the test, naming the step.
alive() { kill -0 "$gui" 2>/dev/null; }
step() { alive || fail "the window quit before step $1"; }
size=(1280 800)
eye_corner=53  # the outer eye corner: no animation unit moves it, so the drag holds the face

# The project: frame 0 from the automatic start; its picture, for the frame's size.
bash "$here/start_project.sh" "$candide" "$media" "$work" 20 || fail "see above"
env -u DISPLAY "$candide" render "$media" --fits "$work/p.csv" --frames 0:1 -o "$work/picture/" >/dev/null 2>&1 ||
  fail "could not render frame 0"
picture=$(ls "$work"/picture/*.png | head -1)
cp "$work/p.json" "$work/start.json"
vertices() { "$candide" export "$1" --format pts --points all --no-images -o "$2" >/dev/null && echo "$2/frame_000000.pts"; }
start_pts=$(vertices "$work/start.json" "$work/start_pts") || fail "could not export the start project"

exec 3< <(Xvfb -displayfd 1 -screen 0 "${size[0]}x${size[1]}x24" -nolisten tcp 2>"$work/xvfb.log")
xvfb=$!
trap 'kill "${gui:-}" 2>/dev/null || true; kill "$xvfb" 2>/dev/null || true' EXIT
read -r -t 20 display <&3 || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
export DISPLAY=:$display
HOME=$work XDG_CONFIG_HOME=$work/config "$candide" gui "$work/p.json" --size "${size[0]}x${size[1]}" --frame-times "$work/times.csv" \
  --autosave-seconds 600 >"$work/gui.log" 2>&1 &
gui=$!
win=$(timeout 30 xdotool search --sync --onlyvisible --name "Candide Studio" 2>/dev/null | head -1) ||
  fail "the window did not appear"
xdotool windowfocus --sync "$win"
rest=(600 788)  # on the status line, away from every control

source "$here/window_settle.sh"
# Ctrl+S, and wait for the save: the project is written whole and renamed into place, so its
# inode changes; the saved copy is kept as $1.
saved_as() {
  local was
  was=$(stat -c '%i %y' "$work/p.json")
  xdotool key ctrl+s
  for _ in $(seq 100); do
    [[ $(stat -c '%i %y' "$work/p.json" 2>/dev/null) != "$was" ]] && { settle; cp "$work/p.json" "$work/$1"; return; }
    sleep 0.1
  done
  fail "Ctrl+S did not save the project ($1)"
}
# A drag as a hand makes one: press on the vertex, move in steps, and let go either once the
# mouse has stopped ("stop") or with the last move ("flick": xdotool sends the move and the
# release back to back, so the window reads both in one UI frame).
drag_vertex() {
  local x=$1 y=$2 dx=$3 dy=$4 steps=$5 how=$6 i
  xdotool mousemove --window "$win" "$x" "$y"
  settle
  xdotool mousedown 1
  sleep 0.1
  for i in $(seq $((steps - 1))); do
    xdotool mousemove --window "$win" $((x + dx * i / steps)) $((y + dy * i / steps))
    sleep 0.05
  done
  if [[ $how == flick ]]; then
    xdotool mousemove --window "$win" $((x + dx)) $((y + dy)) mouseup 1
  else
    xdotool mousemove --window "$win" $((x + dx)) $((y + dy))
    settle
    xdotool mouseup 1
  fi
  settle
  xdotool mousemove --window "$win" "${rest[@]}"
  settle
}
xdotool mousemove --window "$win" "${rest[@]}"
settle

# a. The drag.
step a
read -r px py zoom < <(check press "$picture" "$start_pts" "$eye_corner" "${size[@]}") || fail "see above"
drag_vertex "$px" "$py" 0 14 5 stop
saved_as dragged.json
dragged_pts=$(vertices "$work/dragged.json" "$work/dragged_pts") || fail "could not export dragged.json"
check dragged "$work/start.json" "$start_pts" "$work/dragged.json" "$dragged_pts" 0 "$eye_corner" 0 14 "$zoom"
echo "a. drag: frame 0 a key, vertex $eye_corner its pin"

# b. Undo.
step b
xdotool key ctrl+z
saved_as undone.json
check same "$work/start.json" "$work/undone.json" 0
echo "b. undo: frame 0 and its pins as before the drag"

# d. K after a drag; Shift+K.
step d
drag_vertex "$px" "$py" 0 14 5 stop
xdotool key k
saved_as keyed.json
check status "$work/keyed.json" 0 key
xdotool key shift+k
saved_as unkeyed.json
check status "$work/unkeyed.json" 0 adapted
unkeyed_pts=$(vertices "$work/unkeyed.json" "$work/unkeyed_pts") || fail "could not export unkeyed.json"
echo "d. K after a drag leaves frame 0 a key; Shift+K unmarks it"

# e. A drag let go while the mouse still moves ends where the mouse let go: the chin, which
# the jaw drop moves, down 12 px in two steps, so the last step alone is 3 image px.
chin=10
step e
read -r px py zoom < <(check press "$picture" "$unkeyed_pts" "$chin" "${size[@]}") || fail "see above"
drag_vertex "$px" "$py" 0 12 2 flick
saved_as flicked.json
flicked_pts=$(vertices "$work/flicked.json" "$work/flicked_pts") || fail "could not export flicked.json"
check reached "$unkeyed_pts" "$flicked_pts" "$chin" 0 12 "$zoom"
echo "e. a drag let go while moving ends at the cursor"

# c. Quitting with unsaved work. Only the screen shows the prompt: a row of buttons that were
# not there before it (x11_probe.py). Once it is up the window must go quiet again (settle):
# a prompt left waiting once redrew at the display's rate.
prompt_buttons() {  # since screenshot $1: the prompt's button centres "x y", left to right
  for _ in $(seq 40); do
    probe shot "$work/screen.ppm" && probe prompt "$1" "$work/screen.ppm" && return
    sleep 0.25
  done
  return 1
}
click() {
  xdotool mousemove --window "$win" "$1" "$2"
  sleep 0.3
  xdotool click 1
}
step c
xdotool key shift+k  # frame 0 unmarked, not saved
settle
probe shot "$work/before_quit.ppm"
faces_before=$(probe buttons "$work/before_quit.ppm")
# File → Quit: the menu's title is the menu bar's first item; Quit is the menu's last, one
# text line above the bottom edge of the opened menu (the lowest row that changed under it).
click 20 11
settle
probe shot "$work/file_menu.ppm"
bottom=$(probe menu-bottom "$work/before_quit.ppm" "$work/file_menu.ppm" 2 60) || fail "the File menu did not open"
click 30 $((bottom - 13))
mapfile -t buttons < <(prompt_buttons "$work/before_quit.ppm") || true
alive || fail "File → Quit with unsaved changes quit without asking"
((${#buttons[@]} == 3)) || fail "File → Quit with unsaved changes showed no Save/Discard/Cancel prompt"
settle
# shellcheck disable=SC2086  # "x y"
click ${buttons[2]}
xdotool mousemove --window "$win" "${rest[@]}"
settle
alive || fail "Cancel in the quit prompt quit"
probe shot "$work/cancelled.ppm"
[[ $(probe buttons "$work/cancelled.ppm") == "$faces_before" ]] || fail "after Cancel the window is not as before the quit"
echo "c. File → Quit with unsaved changes: the window stays behind a ${#buttons[@]}-button prompt; Cancel keeps it running"

# Closing the window (what a window manager sends for the close button) asks too; Save then
# writes the session, and the window quits.
probe shot "$work/before_close.ppm"
probe close "$win"
mapfile -t buttons < <(prompt_buttons "$work/before_close.ppm") || true
alive || fail "closing the window with unsaved changes quit without asking"
((${#buttons[@]} == 3)) || fail "closing the window with unsaved changes showed no prompt"
settle
# shellcheck disable=SC2086
click ${buttons[0]}
for _ in $(seq 100); do alive || break; sleep 0.1; done
alive && fail "Save in the quit prompt did not quit"
wait "$gui" || fail "the window exited with status $?"
gui=
check same "$work/flicked.json" "$work/p.json" 0 adapted
echo "c. closing the window with unsaved changes asks; Save wrote the unmarked frame 0 and quit"

echo "PASS"

#!/usr/bin/env bash
# What the GUI's frames cost in a real window: Xvfb at 1280×800, `candide gui` on a project
# of franck.mp4 whose range is 1000 frames, driven with xdotool (Ctrl+B propagates), then
# left idle. Prints the median, p90 and maximum UI frame time during the run (from the
# window's --frame-times CSV) and the CPU the idle window used, in ticks of 10 ms.
#   bash tests/bench/gui_window_frame_times.sh BUILD_DIR [IDLE_SECONDS]
# SHOT=F.png keeps a screenshot of the idle window, KEEP_TIMES=F.csv the frame-time log.
# Needs xvfb, xdotool and imagemagick (Debian packages). A measurement, not a test: the
# machine's load decides the figures, so quote it (uptime) beside them.
set -euo pipefail
build=${1:?usage: gui_window_frame_times.sh BUILD_DIR [IDLE_SECONDS]}
idle=${2:-20}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
candide=$build/candide
work=$(mktemp -d)
trap 'kill "${gui:-}" "${xvfb:-}" 2>/dev/null || true; rm -rf "$work"' EXIT

# A project: frame 0 from the landmark start, the range set to 1000 frames.
"$candide" track "$repo/assets/media/franck.mp4" --detect --frames 0:1 --project "$work/p.json" -o "$work/p.csv" >/dev/null 2>&1
python3 - "$work/p.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["session"] = {"current_frame": 0, "pins": [], "range": "frames", "range_frames": 1000}
json.dump(p, open(sys.argv[1], "w"))
PY

display=:$((90 + RANDOM % 9))
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
sleep 1
export DISPLAY=$display
HOME=$work "$candide" gui "$work/p.json" --size 1280x800 --frame-times "$work/times.csv" --autosave-seconds 600 \
  >"$work/gui.log" 2>&1 &
gui=$!
for _ in $(seq 50); do xdotool search --name "Candide Studio" >/dev/null 2>&1 && break; sleep 0.2; done
win=$(xdotool search --name "Candide Studio" | head -1)
sleep 2
# The window takes the keyboard focus (there is no window manager to give it), the pointer
# rests on the status line, and xdotool's keys reach the window through XTEST.
xdotool windowfocus "$win"
xdotool mousemove --window "$win" 600 788
sleep 0.5
xdotool key ctrl+b
# Wait for the run to end (no CPU for three seconds in a row), then measure the idle window.
ticks() { awk '{print $14 + $15}' "/proc/$gui/stat"; }
prev=$(ticks); quiet=0
while ((quiet < 3)); do
  sleep 1; now=$(ticks)
  if ((now - prev < 20)); then quiet=$((quiet + 1)); else quiet=0; fi
  prev=$now
done
start=$(ticks); sleep "$idle"; end=$(ticks)
[[ -n ${SHOT:-} ]] && import -window root "$SHOT"
[[ -n ${KEEP_TIMES:-} ]] && cp "$work/times.csv" "$KEEP_TIMES"
kill -9 "$gui"; wait "$gui" 2>/dev/null || true
python3 - "$work/times.csv" "$((end - start))" "$idle" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
run = sorted(float(r["ms"]) for r in rows if r["job_running"] == "1")
frames = max(int(r["current_frame"]) for r in rows)
if not run:
    sys.exit("no UI frame was drawn during a run: did Ctrl+B reach the window?")
p90 = run[int(0.9 * (len(run) - 1))]
print(f"during the run: {len(run)} UI frames, median {statistics.median(run):.1f} ms, p90 {p90:.1f} ms, "
      f"max {run[-1]:.1f} ms, {sum(1 for v in run if v > 50)} over 50 ms; last frame shown {frames}")
ticks, idle = int(sys.argv[2]), float(sys.argv[3])
print(f"idle: {ticks} CPU ticks in {idle:.0f} s = {ticks / idle:.2f} % of a core")
PY

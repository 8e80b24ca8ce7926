#!/usr/bin/env bash
# Quick key taps in a real window: Xvfb, `candide gui` on a franck.mp4 project whose range is
# 20 frames, keys sent with xdotool (XTEST). `xdotool key` presses and releases a key back to
# back, well within one UI frame, which is the tap Dear ImGui 1.86 alone would miss.
#   1. Ctrl+B starts a run;
#   2. the moment the window's frame-time log shows the run ended, Ctrl+B again must start a
#      second run (a tap right after a run was once lost);
#   3. after it, a Ctrl+S tap must write the project with both runs' frames.
#   window_keys_test.sh CANDIDE MEDIA WORK_DIR
# Needs xvfb and xdotool (Debian packages, installed by .ci/setup).
set -euo pipefail
candide=${1:?usage: window_keys_test.sh CANDIDE MEDIA WORK_DIR}
media=${2:?}
work=${3:?}
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; [[ -f $work/gui.log ]] && sed 's/^/  gui: /' "$work/gui.log" >&2; exit 1; }
for tool in Xvfb xdotool python3; do command -v "$tool" >/dev/null || fail "$tool is not installed"; done

# The project: frame 0 from the automatic start, the range 20 frames.
bash "$(dirname "${BASH_SOURCE[0]}")/start_project.sh" "$candide" "$media" "$work" 20 || fail "see above"

# Xvfb writes its display number to the pipe once it accepts connections.
exec 3< <(Xvfb -displayfd 1 -screen 0 1280x800x24 -nolisten tcp 2>"$work/xvfb.log")
xvfb=$!
trap 'kill "${gui:-}" 2>/dev/null || true; kill "$xvfb" 2>/dev/null || true' EXIT
read -r -t 20 display <&3 || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
export DISPLAY=:$display
HOME=$work XDG_CONFIG_HOME=$work/config "$candide" gui "$work/p.json" --size 1280x800 --frame-times "$work/times.csv" --autosave-seconds 600 \
  >"$work/gui.log" 2>&1 &
gui=$!
# The window mapped and its first frames drawn; a key sent before it has the focus goes to
# the root window, which is the test's fault, not a lost tap.
win=$(timeout 30 xdotool search --sync --onlyvisible --name "Candide Studio" 2>/dev/null | head -1) ||
  fail "the window did not appear"
for _ in $(seq 100); do
  (($(wc -l <"$work/times.csv" 2>/dev/null || echo 0) > 3)) && break
  sleep 0.2
done
xdotool windowfocus --sync "$win"
xdotool mousemove --window "$win" 600 788  # on the status line, away from every control
sleep 0.5

# Waits (up to $2 s) until the frame-time log's job_running column has gone through the
# pattern $1 ("1": a run is seen; "10": a run seen and then its end), counting from row $3.
wait_for_runs() {
  python3 - "$work/times.csv" "$1" "$2" "${3:-0}" <<'PY'
import csv, sys, time
path, pattern, limit, start = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
deadline = time.time() + limit
while time.time() < deadline:
    try:
        rows = list(csv.DictReader(open(path)))[start:]
    except FileNotFoundError:
        rows = []
    seen = ""
    for r in rows:
        if len(seen) < len(pattern) and r["job_running"] == pattern[len(seen)]:
            seen += r["job_running"]
    if seen == pattern:
        print(len(rows) + start)
        sys.exit(0)
    time.sleep(0.02)
sys.exit(1)
PY
}

# As a headless script (headless_runner.cpp): a window that quits before the last step fails
# the test, naming the step it did not get to.
step() { kill -0 "$gui" 2>/dev/null || fail "the window quit before step '$1'"; }

step "the first Ctrl+B"
xdotool key ctrl+b
row=$(wait_for_runs 10 120) || fail "the first Ctrl+B did not start and finish a run"
step "the second Ctrl+B"
xdotool key ctrl+b  # a tap the moment the run has ended
wait_for_runs 10 120 "$row" >/dev/null || fail "a Ctrl+B tapped right after a run ended was lost"
step "Ctrl+S"
xdotool key ctrl+s
python3 - "$work/p.json" <<'PY' || fail "a Ctrl+S tap did not save both runs' frames"
import json, sys, time
deadline = time.time() + 20
while time.time() < deadline:
    try:
        frames = json.load(open(sys.argv[1]))["frames"]
        if len(frames) >= 41:
            print(f"saved {len(frames)} fitted frames")
            sys.exit(0)
    except (ValueError, KeyError, OSError):
        pass
    time.sleep(0.1)
sys.exit(1)
PY
step "the end (the window must still be up)"
echo "PASS: two runs and a save from three key taps"

#!/usr/bin/env bash
# What the viewport's passes cost a UI frame during a run: the headless GUI (OSMesa,
# llvmpipe on one thread, 1280×800) auto-fits franck.mp4's frame 0 and propagates 400 frames
# (gui_view_passes.json), alternately as the viewport is drawn now (the scene drawn straight
# into the window's framebuffer, app/gui/view_scene.h) and the previous way
# (CANDIDE_GUI_VIEW_PASSES=copy: into the off-screen target, then copied), RUNS times each. Prints each run's median, p90 and maximum
# UI frame time during the propagation (frame_times.csv), then the medians over the runs and
# their ratio. A measurement, not a test: quote the load (uptime) beside it.
#   bash tests/bench/gui_view_passes.sh BUILD_DIR [RUNS]
set -euo pipefail
build=${1:?usage: gui_view_passes.sh BUILD_DIR [RUNS]}
runs=${2:-3}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export LP_NUM_THREADS=1 GALLIUM_DRIVER=llvmpipe
uptime
for ((i = 0; i < runs; ++i)); do
  for way in now copy; do
    out=$work/$way$i
    CANDIDE_GUI_VIEW_PASSES=$way "$build/candide" gui --headless --size 1280x800 \
      --script "$repo/tests/bench/gui_view_passes.json" --out "$out" "$repo/assets/media/franck.mp4" >/dev/null
    python3 - "$out/frame_times.csv" "$way" <<'PY'
import csv, statistics, sys
run = sorted(float(r["ms"]) for r in csv.DictReader(open(sys.argv[1])) if r["job_running"] == "1")
print(f"{sys.argv[2]:6s} {len(run)} UI frames in the run: median {statistics.median(run):.1f} ms, "
      f"p90 {run[int(0.9 * (len(run) - 1))]:.1f} ms, max {run[-1]:.1f} ms")
PY
  done
done | tee "$work/runs.txt"
python3 - "$work/runs.txt" <<'PY'
import re, statistics, sys
by = {"now": [], "copy": []}
for line in open(sys.argv[1]):
    way, median = line.split()[0], float(re.search(r"median ([0-9.]+)", line).group(1))
    by[way].append(median)
now, copy = statistics.median(by["now"]), statistics.median(by["copy"])
print(f"median of the runs' medians: now {now:.1f} ms, copy {copy:.1f} ms, now/copy {now / copy:.2f}")
PY
uptime

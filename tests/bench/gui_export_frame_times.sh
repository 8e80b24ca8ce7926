#!/usr/bin/env bash
# What a UI frame costs while the GUI exports a franck.mp4 project of 3880 fitted frames (each
# frame's .pts and PNG image): the headless GUI (OSMesa, llvmpipe on one thread,
# 1280×800) opens File → Export…, exports into a folder and waits for the end. Prints the
# median, p90 and maximum UI frame time while the export ran (frame_times.csv), the frames
# over 100 ms, and the export's wall time; beside them the same session's idle frames before
# the export (300 frames), drawn under the same machine load. With BASELINE=path/to/older/candide, the same
# project through that binary's File → Export .pts… (written on the UI thread) for comparison:
# its longest UI frame. A measurement, not a test: quote the load (uptime) beside it.
#   bash tests/bench/gui_export_frame_times.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: gui_export_frame_times.sh BUILD_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
media=$repo/assets/media/franck.mp4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export LP_NUM_THREADS=1 GALLIUM_DRIVER=llvmpipe HOME=$work
uptime
# The project: a real auto-fit of frame 0, copied to every frame as a propagation would leave it.
"$build/candide" gui --headless --script "$repo/assets/gui/autofit.json" --out "$work/seed" "$media" >/dev/null
python3 - "$work/seed/project.json" "$work/franck.candide.json" "$media" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
first = p["frames"][0]
n = 3880
p["media"]["path"] = sys.argv[3]
p["frames"] = [dict(first, frame=f, status="key" if f == 0 else "propagated") for f in range(n)]
p.pop("session", None)
json.dump(p, open(sys.argv[2], "w"))
print(f"project: {n} fitted frames")
PY
cat >"$work/export.json" <<JSON
{"steps":[{"frames":300},{"click":"File"},{"frames":2},{"click":"Export…"},{"frames":2},
 {"click":"export folder"},{"frames":1},{"key":"Ctrl+A"},{"type":"$work/set"},{"frames":1},
 {"click":"Export"},{"wait_job":true},{"frames":2}]}
JSON
start=$(date +%s.%N)
"$build/candide" gui --headless --size 1280x800 --autosave-seconds 600 --script "$work/export.json" --out "$work/out" \
  "$work/franck.candide.json" >/dev/null
end=$(date +%s.%N)
echo "exported: $(($(wc -l <"$work/set/index.csv") - 1)) frames, $(ls "$work/set" | grep -c png) images, in $(echo "$end - $start" | bc) s (the whole session)"
python3 - "$work/out/frame_times.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
idle = sorted(float(r["ms"]) for r in rows[20:290])  # before the export, the same window drawn idle
print(f"before it (the same session, idle): {len(idle)} UI frames, median {statistics.median(idle):.1f} ms, "
      f"p90 {idle[int(0.9 * (len(idle) - 1))]:.1f} ms, max {idle[-1]:.1f} ms")
run = sorted(float(r["ms"]) for r in rows if r["job_running"] == "1")
print(f"during the export: {len(run)} UI frames, median {statistics.median(run):.1f} ms, "
      f"p90 {run[int(0.9 * (len(run) - 1))]:.1f} ms, max {run[-1]:.1f} ms, {sum(v > 100 for v in run)} over 100 ms")
PY
if [[ -n ${BASELINE:-} ]]; then
  cat >"$work/old.json" <<JSON
{"steps":[{"frames":2},{"click":"File"},{"frames":2},{"click":"Export .pts…"},{"frames":3}]}
JSON
  "$BASELINE" gui --headless --size 1280x800 --autosave-seconds 600 --script "$work/old.json" --out "$work/old" \
    "$work/franck.candide.json" >/dev/null
  python3 - "$work/old/frame_times.csv" <<'PY'
import csv, sys
ms = sorted(float(r["ms"]) for r in csv.DictReader(open(sys.argv[1])))
print(f"baseline (Export .pts… on the UI thread, no images): longest UI frame {ms[-1]:.0f} ms")
PY
fi
uptime

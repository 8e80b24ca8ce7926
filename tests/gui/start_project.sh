#!/usr/bin/env bash
# The project the window tests open: MEDIA's frame 0 from the automatic start (`track
# --detect`), the propagation range RANGE frames, nothing pinned. Writes DIR/p.json and the
# track's DIR/p.csv; says why on stderr and exits non-zero when it cannot.
#   start_project.sh CANDIDE MEDIA DIR RANGE
set -euo pipefail
candide=${1:?usage: start_project.sh CANDIDE MEDIA DIR RANGE}
media=${2:?}
dir=${3:?}
range=${4:?}
"$candide" track "$media" --detect --frames 0:1 --project "$dir/p.json" -o "$dir/p.csv" >"$dir/track.log" 2>&1 || {
  echo "could not make the start project: $(cat "$dir/track.log")" >&2
  exit 1
}
python3 - "$dir/p.json" "$range" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["session"] = {"current_frame": 0, "pins": [], "range": "frames", "range_frames": int(sys.argv[2])}
json.dump(p, open(sys.argv[1], "w"))
PY

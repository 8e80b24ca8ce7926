#!/usr/bin/env bash
# An exported training set as menpo reads it, checked from outside (tests/export/menpo_reading.py
# reads the files as menpo's importers do; candide_dlib_points is dlib and OpenCV alone):
#   1. dlib's 68 points on franck.mp4's frame 0, read by OpenCV, start a 20-frame track
#      (--init-landmarks, written 1-based as .pts);
#   2. --points ibug68 as .pts: the first frame's points against dlib's (mean offset within
#      0.1 px, iBUG order), and dlib on the exported frame_000000.png finds the same points as
#      on the video's frame 0 (the image is the video's frame 0, lossless);
#   3. the default point set (104) as LJSON v3, with triangles.txt; 4. all 113 with JPEG images.
#   menpo_reading_test.sh CANDIDE DLIB_POINTS MEDIA PREDICTOR WORK_DIR
set -euo pipefail
candide=$1 dlib_points=$2 media=$3 predictor=$4 work=$5
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
check() { python3 "$here/menpo_reading.py" "$@"; }
rm -rf "$work" && mkdir -p "$work"
"$dlib_points" "$predictor" "$media" 0 >"$work/dlib.txt"
awk 'BEGIN { print "version: 1"; print "n_points: 68"; print "{" } { print $1 + 1, $2 + 1 } END { print "}" }' \
  "$work/dlib.txt" >"$work/dlib.pts"
"$candide" track "$media" --init-landmarks "$work/dlib.pts" --frames 0:20 --project "$work/p.json" -o "$work/p.csv" >/dev/null

"$candide" export "$work/p.json" --format pts --points ibug68 -o "$work/ibug" >/dev/null
check "$work/ibug" --points 68 --dlib "$work/dlib.txt"
"$dlib_points" "$predictor" "$work/ibug/frame_000000.png" >"$work/dlib_on_export.txt"
cmp "$work/dlib.txt" "$work/dlib_on_export.txt" || { echo "FAIL: the exported frame_000000.png is not the video's frame 0"; exit 1; }

"$candide" export "$work/p.json" --format ljson -o "$work/meshed" >/dev/null
check "$work/meshed" --points 104
"$candide" export "$work/p.json" --format pts --points all --jpeg-quality 90 -o "$work/all" >/dev/null
check "$work/all" --points 113

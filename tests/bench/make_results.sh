#!/usr/bin/env bash
# Regenerates tests/bench/RESULTS.md from scratch: each section runs the command that makes its
# figures and records its output, stamped with the date, `git rev-parse --short HEAD` and the
# load average it was made at. The file is written beside its place and moved in at the end,
# so a run that fails part-way leaves the previous RESULTS.md as it was.
#
#   bash tests/bench/make_results.sh [--full] [BUILD_DIR]      (BUILD_DIR default: build)
#
# Without --full only the short sections run (a few minutes on 2 cores): candide bench, the
# sample video by each adapter, the Google Benchmark cases that take seconds, the tests that
# print the drag, key re-fit and σ figures. --full adds the long ones (an hour or more here):
# the synthetic sequences and their evals, the start budget, the review check's cost, the
# whole 4800-frame track, the GUI's frame times (headless and in an Xvfb window), and the
# scripts whose figures the README never carried (dlib_ratio.sh, gui_export_frame_times.sh,
# independent_truth_starts.py). A measurement, not a test: run it on a machine left alone.
set -euo pipefail
full=0
if [ "${1:-}" = "--full" ]; then full=1; shift; fi
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$repo/build}" && pwd)
candide=$build/candide
bench=$build/tests/candide_bench
[ -x "$candide" ] || { echo "make_results.sh: no candide binary in '$build'." >&2; exit 1; }
[ -x "$bench" ] || { echo "make_results.sh: no tests/candide_bench in '$build' (CANDIDE_BUILD_BENCHMARKS)." >&2; exit 1; }
media=$repo/assets/media
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export LP_NUM_THREADS=1 GALLIUM_DRIVER=llvmpipe
out=$work/RESULTS.md
cd "$repo"

# A section's head: its title, when and at which commit it was made, and the command.
section() {
  local title=$1 command=$2
  {
    echo "## $title"
    echo
    echo "Made $(date -u '+%Y-%m-%d %H:%M UTC') at $(git -C "$repo" rev-parse --short HEAD), load $(cut -d' ' -f1-3 /proc/loadavg), by:"
    echo
    echo '```'
    echo "$command"
    echo '```'
    echo
  } >> "$out"
}
# Runs the rest of the line and appends what it prints (stdout and stderr) as a block.
record() {
  { echo '```'; "$@" 2>&1; echo '```'; echo; } >> "$out"
}
# The per-frame CSV's summary: frames tracked, ms and evaluations per frame, mean Eq. 4 error.
csv_summary() {
  python3 - "$1" <<'PY'
import csv, statistics, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["error"]]
print(f"{len(rows)} fitted frames: {statistics.mean(float(r['ms']) for r in rows):.2f} ms, "
      f"{statistics.mean(float(r['evaluations']) for r in rows):.0f} evaluations a frame, "
      f"mean Eq. 4 error {statistics.mean(float(r['error']) for r in rows):.1f}")
PY
}
# The median of a headless GUI run's UI frame times (frame_times.csv's ms column).
frame_time_median() {
  python3 - "$1" <<'PY'
import csv, statistics, sys
ms = [float(r["ms"]) for r in csv.DictReader(open(sys.argv[1]))]
print(f"{len(ms)} UI frames, median {statistics.median(ms):.1f} ms")
PY
}

cat > "$out" <<EOF
# Measured results

Made by \`bash tests/bench/make_results.sh$([ "$full" = 1 ] && echo " --full")\` on $(date -u '+%Y-%m-%d') at
$(git rev-parse --short HEAD) ($(nproc) cores). Each section names the command that made it; the
figures are its output as printed. Wall times depend on the machine's load (quoted per section);
CPU times and ratios to a baseline measured in the same run are the steadier figures.

EOF

section "Speed of the parts (candide bench)" "build/candide bench"
record "$candide" bench

section "The sample video tracked by each adapter" \
  "build/candide track assets/media/franck.mp4 --detect --method M --frames 0:500 -o M.csv   # M = exhaustive, aam, decoupled"
for m in exhaustive aam decoupled; do
  "$candide" track "$media/franck.mp4" --detect --method "$m" --frames 0:500 -o "$work/$m.csv" > "$work/$m.log" 2>&1
  echo "$m: $(csv_summary "$work/$m.csv")" >> "$work/adapters.txt"
done
record cat "$work/adapters.txt"

section "σ from many views" "build/tests/candide_tests --gtest_filter='ShapeFromFrames.*'"
record "$build/tests/candide_tests" --gtest_filter='ShapeFromFrames.*'

section "The vertex drag and the key frames' re-fit" \
  "(cd build && ctest -R 'GuiDrag|DragFit|GuiShapeKeys|KeyRefit' -V)
build/tests/candide_bench --benchmark_filter='VertexDrag|KeyRefit' --benchmark_repetitions=5"
record bash -c "cd '$build' && ctest -R 'GuiDrag|DragFit|GuiShapeKeys|KeyRefit' -V | grep -E '^[0-9]+: [^[]' || true"
record "$bench" --benchmark_filter='VertexDrag|KeyRefit' --benchmark_repetitions=5

section "Frame records, textures and decoding ahead (Google Benchmark)" \
  "build/tests/candide_bench --benchmark_filter='FrameRecords|FrameVertices|Reconstruct|DecodeAhead' --benchmark_repetitions=5"
record "$bench" --benchmark_filter='FrameRecords|FrameVertices|Reconstruct|DecodeAhead' --benchmark_repetitions=5

if [ "$full" = 1 ]; then
  section "Long videos and large projects (Google Benchmark)" \
    "build/tests/candide_bench --benchmark_filter='LongVideo|Project'"
  record "$bench" --benchmark_filter='LongVideo|Project'

  section "The whole 4800-frame sample tracked" \
    "/usr/bin/time -v build/candide track assets/media/franck.mp4 --detect -o f.csv --project p.json"
  record bash -c "/usr/bin/time -v '$candide' track '$media/franck.mp4' --detect -o '$work/f.csv' --project '$work/p.json' 2>&1 \
    | grep -E 'tracked|lost|Elapsed|Maximum resident' || true"

  section "The paper's Figure 6 experiment" \
    "build/candide fit assets/media/franck_02045.jpg --detect --detector haar -o franck_fit.json
build/candide synth --image assets/media/franck_02045.jpg --fit franck_fit.json --frames 250 --motion P -o seq_P   # P = smooth, fast
build/candide eval seq_P -o report_P
build/candide eval seq_P --methods exhaustive --search paper -o report_P_paper"
  "$candide" fit "$media/franck_02045.jpg" --detect --detector haar -o "$work/franck_fit.json" > /dev/null
  for profile in smooth fast; do
    "$candide" synth --image "$media/franck_02045.jpg" --fit "$work/franck_fit.json" --frames 250 --motion "$profile" \
      -o "$work/seq_$profile" > /dev/null
    "$candide" eval "$work/seq_$profile" -o "$work/report_$profile" > /dev/null
    "$candide" eval "$work/seq_$profile" --methods exhaustive --search paper -o "$work/report_${profile}_paper" > /dev/null
    record cat "$work/report_$profile/summary.md" "$work/report_${profile}_paper/summary.md"
  done

  section "Every start path on synthetic people" \
    "build/candide fit assets/media/FACE.jpg --detect -o FACE.json
build/candide synth --image assets/media/FACE.jpg --fit FACE.json --frames 250 --motion smooth --random-shape SEED -o seq_FACE
build/candide eval seq_FACE --methods exhaustive,decoupled --start S -o report_FACE_S   # S = truth, landmarks, haar
build/candide eval seq_FACE --methods exhaustive --start detect --shape-frames K -o report_FACE_detectK   # K = 1, 10
(FACE, SEED = franck_02045 2, audrey 3, cage 4, SeanConnery 5)"
  seed=2
  for face in franck_02045 audrey cage SeanConnery; do
    "$candide" fit "$media/$face.jpg" --detect -o "$work/$face.json" > /dev/null
    "$candide" synth --image "$media/$face.jpg" --fit "$work/$face.json" --frames 250 --motion smooth \
      --random-shape "$seed" -o "$work/seq_$face" > /dev/null
    for start in truth landmarks haar; do
      "$candide" eval "$work/seq_$face" --methods exhaustive,decoupled --start "$start" -o "$work/report_${face}_$start" > /dev/null
      record cat "$work/report_${face}_$start/summary.md"
    done
    for k in 1 10; do
      "$candide" eval "$work/seq_$face" --methods exhaustive --start detect --shape-frames "$k" \
        -o "$work/report_${face}_detect$k" > /dev/null
      record cat "$work/report_${face}_detect$k/summary.md"
    done
    seed=$((seed + 1))
  done

  section "The landmark start's error budget" \
    "build/tests/candide_start_budget seq_franck_02045 seq_audrey seq_cage seq_SeanConnery   # the sequences above"
  record "$build/tests/candide_start_budget" "$work/seq_franck_02045" "$work/seq_audrey" "$work/seq_cage" "$work/seq_SeanConnery"

  section "The start paths on sequences whose truth no start made" \
    "python3 tests/bench/independent_truth_starts.py build/candide --work WORK"
  record python3 "$repo/tests/bench/independent_truth_starts.py" "$candide" --work "$work/independent_truth"

  section "The review check's cost in track" "bash tests/bench/review_check_cost.sh build 0:1000 3 10 25 50"
  record bash "$repo/tests/bench/review_check_cost.sh" "$build" 0:1000 3 10 25 50

  section "The review check's cost in the GUI's propagation" "bash tests/bench/gui_review_check_cost.sh build 3 500"
  record bash "$repo/tests/bench/gui_review_check_cost.sh" "$build" 3 500

  section "Ours against dlib's 68-point tracker" "bash tests/bench/dlib_ratio.sh build 3"
  record bash "$repo/tests/bench/dlib_ratio.sh" "$build" 3

  section "The frame list's UI frame time" \
    "build/candide gui --headless --script assets/gui/frame_list_4800.json --out OUT/ assets/media/franck.mp4"
  env -u DISPLAY "$candide" gui --headless --script "$repo/assets/gui/frame_list_4800.json" --out "$work/frame_list" \
    "$media/franck.mp4" > /dev/null 2>&1
  record frame_time_median "$work/frame_list/frame_times.csv"

  section "The GUI's frame times during a propagation, headless" "bash tests/bench/gui_view_passes.sh build 3"
  record bash "$repo/tests/bench/gui_view_passes.sh" "$build" 3

  section "The GUI's frame times in a real window (Xvfb)" "bash tests/bench/gui_window_frame_times.sh build 5"
  record bash "$repo/tests/bench/gui_window_frame_times.sh" "$build" 5

  section "The GUI's frame times while it exports" "bash tests/bench/gui_export_frame_times.sh build"
  record bash "$repo/tests/bench/gui_export_frame_times.sh" "$build"
fi

mv "$out" "$repo/tests/bench/RESULTS.md"
echo "wrote tests/bench/RESULTS.md"

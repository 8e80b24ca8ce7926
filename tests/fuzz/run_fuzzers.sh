#!/usr/bin/env bash
# Runs each reader's libFuzzer target for a bounded time, starting from its seed corpus
# (tests/fuzz/corpus/<target>/, never written to: new inputs go to the build tree), two
# targets at a time (the machine has two cores). Exits non-zero when any target reports a
# finding: a crash, an exception other than InputError, a sanitizer report, a leak, a hang
# (one input taking over 10 s) or running out of memory (2 GB).
#   bash tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS [TARGET ...]   (default: all five)
# The input that failed is left in BUILD_DIR/fuzz-work/TARGET/findings/; add it to
# tests/unit/broken_inputs_test.cpp once the reader is fixed.
set -uo pipefail

[[ $# -ge 2 ]] || { echo "usage: bash tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS [TARGET ...]" >&2; exit 2; }
build=$(cd "$1" && pwd -P) seconds=$2
shift 2
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(wfm project pts csv ljson)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)

run_one() {
    local t=$1 bin=$build/tests/fuzz/fuzz_$1 work=$build/fuzz-work/$1
    [[ -x $bin ]] || { echo "fuzz_$t: not built ($bin)"; return 1; }
    rm -rf "$work/findings"
    mkdir -p "$work/corpus" "$work/findings"
    # cwd = the work folder: fuzz_pts writes its temporary input file there.
    (cd "$work" && "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$work/findings/" "$work/corpus" "$here/corpus/$t" >"$work/log" 2>&1)
    local rc=$?
    local runs
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' || true)
    if [[ $rc -eq 0 ]]; then
        echo "fuzz_$t: no finding in ${seconds}s (${runs:-?} inputs, corpus $(ls "$work/corpus" | wc -l) files)"
        return 0
    fi
    echo "fuzz_$t: FINDING (exit $rc); the input is in $work/findings/:"
    ls "$work/findings"
    grep -m1 -B2 -A25 -E 'ERROR: (libFuzzer|AddressSanitizer|LeakSanitizer)|runtime error|terminate called|deadly signal' \
        "$work/log" || tail -n 40 "$work/log"
    return 1
}

status=0
for ((i = 0; i < ${#targets[@]}; i += 2)); do
    pids=()
    for t in "${targets[@]:i:2}"; do
        run_one "$t" &
        pids+=($!)
    done
    for p in "${pids[@]}"; do wait "$p" || status=1; done
done
exit "$status"

# Sourced by the window tests (window_uses_test.sh, window_save_test.sh), which define
# $work (where the window writes times.csv, its --frame-times log) and fail().
# Until the window has drawn what the last input asked for: it draws a few frames after each
# event (and on while a picture decodes), then sleeps, so its frame-time log stops growing.
settle() {
  local before after=-1
  for _ in $(seq 120); do
    before=$after
    after=$(wc -l <"$work/times.csv" 2>/dev/null || echo 0)
    ((after > 3)) && [[ $after == "$before" ]] && return
    sleep 0.25
  done
  fail "the window kept drawing for 30 s after the last input"
}

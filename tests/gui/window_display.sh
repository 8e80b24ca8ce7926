# Sourced by the window tests that start `candide gui` on a 1280×800 Xvfb display
# (window_save_test.sh, window_job_end_test.sh), which define $work and fail().
# start_display: an X server of its own (Xvfb writes its display number to the pipe once it
# accepts connections); the window and the server are killed when the test exits, however it
# ends ($gui is the window's pid, set by the caller once it starts it).
start_display() {
  exec 3< <(Xvfb -displayfd 1 -screen 0 1280x800x24 -nolisten tcp 2>"$work/xvfb.log")
  xvfb=$!
  trap 'kill "${gui:-}" 2>/dev/null || true; kill "$xvfb" 2>/dev/null || true' EXIT
  local display
  read -r -t 20 display <&3 || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
  export DISPLAY=:$display
}
# find_window: the studio's window once it shows, focused, the mouse on its status line (away
# from every control, app/gui/gui_layout.h); sets $win.
find_window() {
  win=$(timeout 30 xdotool search --sync --onlyvisible --name "Candide Studio" 2>/dev/null | head -1) ||
    fail "the window did not appear"
  xdotool windowfocus --sync "$win"
  xdotool mousemove --window "$win" 600 788
}

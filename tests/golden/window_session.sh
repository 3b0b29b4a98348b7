# Sourced by the window tests (tests/golden/*_test.sh): the real mocap-viewer window under an
# Xvfb of the test's own, and waiting for what the window reports instead of a guessed time.
#   open_display NAME FIRST LAST   a scratch folder $dir (under $out) and an Xvfb on the first
#                                  free display in FIRST..LAST; both go at exit, with the viewer
#                                  whose pid is in $viewer_pid
#   state                          the window's state line ($state_file, MOCAP_TEST_STATE: one
#                                  line rewritten after each frame whose state changed)
#   wait_for WHAT PATTERN...       every grep -E pattern matches the state line (60 s at most)
open_display() {
  local tool n
  for tool in Xvfb xdotool; do
    command -v "$tool" > /dev/null || { echo "FAIL: $tool is not installed (third_party/install-deps.sh)"; exit 1; }
  done
  dir=$(mktemp -d "$out/$1.XXXXXX")
  state_file="$dir/ui-state"
  local display=""
  for n in $(seq "$2" "$3"); do
    if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then display=":$n"; break; fi
  done
  [ -n "$display" ] || { echo "FAIL: no free X display number"; exit 1; }
  Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp > "$dir/xvfb.log" 2>&1 &
  xvfb=$!
  viewer_pid=""
  trap 'close_display' EXIT
  export DISPLAY=$display
  for _ in $(seq 50); do xdotool getdisplaygeometry > /dev/null 2>&1 && break; sleep 0.1; done
}
close_display() {
  [ -n "$viewer_pid" ] && kill "$viewer_pid" 2> /dev/null || true
  kill "$xvfb" 2> /dev/null || true
}
state() { cat "$state_file" 2> /dev/null || true; }
wait_for() {
  local what=$1 line ok p
  shift
  for _ in $(seq 600); do
    line=$(state)
    ok=1
    for p in "$@"; do grep -Eq -- "$p" <<< "$line" || { ok=0; break; }; done
    [ $ok -eq 1 ] && return 0
    sleep 0.1
  done
  echo "FAIL: $what: the window never reported '$*' (last state: $(state))"
  cat "$dir/viewer.log" 2> /dev/null
  exit 1
}

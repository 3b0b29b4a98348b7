#!/usr/bin/env bash
# Q during a take asks first: the real mocap-viewer window under its own Xvfb, recording the
# demo stream, driven by xdotool. Q opens the question and the take goes on; Esc keeps
# recording (the take still grows); Q again and "Stop recording and quit" closes the take
# whole and exits 0. Each step waits for the state the window reports (MOCAP_TEST_STATE).
# Usage: window_quit_test.sh MOCAP_VIEWER OUTPUT_DIR
set -euo pipefail
viewer=$1
out=$2
. "$(dirname "$0")/window_session.sh"
open_display window-quit 231 299

frames_on_disk() { sed -n 's/^Frames: *\([0-9]*\).*/\1/p' "$dir/take.bvh" 2> /dev/null || echo 0; }
# wait_frames_above N: the take's patched Frames: count passes N (60 s at most).
wait_frames_above() {
  for _ in $(seq 600); do
    [ "$(frames_on_disk)" -gt "$1" ] 2> /dev/null && return 0
    sleep 0.1
  done
  echo "FAIL: the take did not grow past $1 frames ($(frames_on_disk) on disk)"
  exit 1
}

cd "$dir"
MOCAP_TEST_STATE="$state_file" ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0 \
  "$viewer" --config "$dir/settings.ini" --size 1280x720 --demo --record "$dir/take.bvh" \
  > viewer.log 2>&1 &
viewer_pid=$!
wait_for "the demo stream" "source=demo"
wait_frames_above 0
xdotool mousemove 900 300 click 1  # no window manager: a click gives the window the keys
wait_for "focus" "focused=1"
xdotool key q
wait_for "Q asks" "quit=asking"
kill -0 "$viewer_pid" || { echo "FAIL: Q quit during a take without asking"; exit 1; }
xdotool key Escape
wait_for "Esc keeps recording" "quit=no"
before=$(frames_on_disk)
wait_frames_above "$before"
kill -0 "$viewer_pid" || { echo "FAIL: the window went away after Esc"; exit 1; }
xdotool key q
wait_for "Q asks again" "quit=asking stop_button=[0-9]+,[0-9]+"
button=$(sed -n 's/.*stop_button=\([0-9]*\),\([0-9]*\).*/\1 \2/p' "$state_file")
# shellcheck disable=SC2086
xdotool mousemove $button click 1
for _ in $(seq 300); do kill -0 "$viewer_pid" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$viewer_pid" 2> /dev/null; then echo "FAIL: Stop recording and quit did not quit"; exit 1; fi
wait "$viewer_pid" || { echo "FAIL: mocap-viewer exited $?"; cat viewer.log; exit 1; }
viewer_pid=""
lines=$(awk 'm { n++ } /^Frame Time:/ { m = 1 } END { print n + 0 }' take.bvh)
echo "take: Frames: $(frames_on_disk), motion lines: $lines (more than $before when Esc kept it)"
[ "$(frames_on_disk)" -eq "$lines" ] || { echo "FAIL: the take was not closed whole"; exit 1; }
[ "$lines" -gt "$before" ] || { echo "FAIL: the take stopped growing after Esc"; exit 1; }
echo "PASS: Q during a take asks, Esc keeps recording, Stop and quit closes the take"

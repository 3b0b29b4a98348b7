#!/usr/bin/env bash
# Short key taps at a low frame rate all count: the real mocap-viewer window under its own
# Xvfb at 10 fps (MOCAP_TEST_FRAME_MS=100), driven by xdotool like a person. Each tap (press
# and release a few ms apart, inside one frame) must count: five F12 taps write five
# screenshots, three N taps cycle the labels none -> sensor -> id -> name (saved on quit),
# and the Q tap quits.
# Usage: window_keys_test.sh MOCAP_VIEWER OUTPUT_DIR
set -euo pipefail
viewer=$1
out=$2
. "$(dirname "$0")/window_session.sh"
open_display window-keys 91 160

# Each step waits for what the window reports ($MOCAP_TEST_STATE, one line rewritten after a
# frame whose state changed) or for the files it writes, 60 s at most, not a guessed time.
shot_count() { ls mocap-viewer-*.png 2> /dev/null | wc -l; }

cd "$dir"
MOCAP_TEST_STATE="$state_file" MOCAP_TEST_FRAME_MS=100 \
  ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0 \
  "$viewer" --config "$dir/settings.ini" --size 1280x720 --panels status > viewer.log 2>&1 &
viewer_pid=$!
wait_for "the first frame" 'focused='
# No window manager: the pointer over the window gives it the keys, once the window reports
# the mouse where it is; then a click.
for _ in $(seq 100); do
  xdotool mousemove 630 350 mousemove 640 360
  sleep 0.3
  grep -q 'mouse=640,360 ' "$state_file" 2> /dev/null && break
done
wait_for "the window sees the mouse" 'focused=1 mouse=640,360 '
xdotool click 1
# The taps are paced a few frames apart (the input under test, not a wait for a state).
for _ in 1 2 3 4 5; do xdotool key F12; sleep 0.35; done
for _ in 1 2 3; do xdotool key n; sleep 0.35; done
# The five screenshots written; the N taps queued before Q are handled before it.
for _ in $(seq 600); do [ "$(shot_count)" -ge 5 ] && break; sleep 0.1; done
xdotool key q
for _ in $(seq 100); do kill -0 "$viewer_pid" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$viewer_pid" 2> /dev/null; then echo "FAIL: the Q tap did not quit"; cat viewer.log; exit 1; fi
wait "$viewer_pid" || { echo "FAIL: mocap-viewer exited $?"; cat viewer.log; exit 1; }
viewer_pid=""
shots=$(shot_count)
overlay=$(grep -E '^overlay *=' settings.ini | tr -d ' ' || true)
echo "screenshots from 5 F12 taps: $shots; after 3 N taps: $overlay"
[ "$shots" -eq 5 ] || { echo "FAIL: $shots screenshots for 5 taps"; exit 1; }
[ "$overlay" = "overlay=name" ] || { echo "FAIL: labels '$overlay' after 3 taps (want name)"; exit 1; }
echo "PASS: every tap counted at 10 fps"

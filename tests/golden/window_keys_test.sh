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
for tool in Xvfb xdotool; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool is not installed (third_party/install-deps.sh)"; exit 1; }
done
dir=$(mktemp -d "$out/window-keys.XXXXXX")
display=""
for n in $(seq 91 160); do
  if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then display=":$n"; break; fi
done
[ -n "$display" ] || { echo "FAIL: no free X display number"; exit 1; }
Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp > "$dir/xvfb.log" 2>&1 &
xvfb=$!
viewer_pid=""
cleanup() {
  [ -n "$viewer_pid" ] && kill "$viewer_pid" 2> /dev/null || true
  kill "$xvfb" 2> /dev/null || true
}
trap cleanup EXIT
export DISPLAY=$display
for _ in $(seq 50); do xdotool getdisplaygeometry > /dev/null 2>&1 && break; sleep 0.1; done

cd "$dir"
MOCAP_TEST_FRAME_MS=100 ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0 \
  "$viewer" --config "$dir/settings.ini" --size 1280x720 --panels status > viewer.log 2>&1 &
viewer_pid=$!
for _ in $(seq 100); do xdotool search --name mocap-viewer > /dev/null 2>&1 && break; sleep 0.1; done
sleep 1.5                              # the first frames (shader compile)
xdotool mousemove 640 360 click 1      # no window manager: a click gives the window the keys
sleep 0.5
for _ in 1 2 3 4 5; do xdotool key F12; sleep 0.35; done
for _ in 1 2 3; do xdotool key n; sleep 0.35; done
sleep 1
xdotool key q
for _ in $(seq 100); do kill -0 "$viewer_pid" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$viewer_pid" 2> /dev/null; then echo "FAIL: the Q tap did not quit"; cat viewer.log; exit 1; fi
wait "$viewer_pid" || { echo "FAIL: mocap-viewer exited $?"; cat viewer.log; exit 1; }
viewer_pid=""
shots=$(ls mocap-viewer-*.png 2> /dev/null | wc -l)
overlay=$(grep -E '^overlay *=' settings.ini | tr -d ' ' || true)
echo "screenshots from 5 F12 taps: $shots; after 3 N taps: $overlay"
[ "$shots" -eq 5 ] || { echo "FAIL: $shots screenshots for 5 taps"; exit 1; }
[ "$overlay" = "overlay=name" ] || { echo "FAIL: labels '$overlay' after 3 taps (want name)"; exit 1; }
echo "PASS: every tap counted at 10 fps"

#!/usr/bin/env bash
# The Windows viewer with its window open (Wine, an Xvfb display) recording a live stream
# from the Linux mocap-stream-sim over loopback TCP: the take must hold exactly the clip's
# values, and the window's counters (MOCAP_TEST_STATE: frames received and recorded) must move
# while it runs. A picture of the window is taken half way (import -window root). Then
# Ctrl+C of a headless take must close it cleanly.
# Prints one line per test and closes with "N passed, N failed".
#   live_window_test.sh LINUX_BUILD MINGW_BUILD [SHOT.png]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
linux=${1:?usage: live_window_test.sh LINUX_BUILD MINGW_BUILD [SHOT.png]}
mingw=${2:?usage: live_window_test.sh LINUX_BUILD MINGW_BUILD [SHOT.png]}
work=$mingw/tests/output/wine-live-window
shot=${3:-$work/window.png}
clip=$root/assets/demo.bvh
mkdir -p "$work"
passed=0 failed=0
pass() { passed=$((passed + 1)); echo "PASS $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }
for f in "$linux/app/mocap-viewer" "$linux/app/mocap-stream-sim" "$mingw/app/mocap-viewer.exe"; do
  [ -x "$f" ] || { echo "FAIL live window: $f is not built"; echo "0 passed, 1 failed"; exit 1; }
done

display=""
for n in $(seq 181 220); do [ -e "/tmp/.X$n-lock" ] || { display=:$n; break; }; done
Xvfb "$display" -screen 0 1920x1200x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb=$!
sender=""
cleanup() {
  [ -n "$sender" ] && kill "$sender" 2>/dev/null
  kill "$xvfb" 2>/dev/null; wait 2>/dev/null
}
trap cleanup EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
export MOCAP_WINE_DISPLAY=$display
# Wine's desktop belongs to its server and takes its size from the first display it met; a
# server that ran programs without a display (the ctest run) has a 1024x768 one, which clips
# the windows. So this prefix's server is stopped: the next program starts one on this display.
WINEPREFIX=${WINEPREFIX:-$mingw/wineprefix} /usr/lib/wine/wineserver -k 2>/dev/null
WINEPREFIX=${WINEPREFIX:-$mingw/wineprefix} timeout 20 /usr/lib/wine/wineserver -w 2>/dev/null

# The port a mocap-stream-sim started with --port 0 printed into LOG (10 s at most; empty if none).
sender_port() {
  local port=""
  for _ in $(seq 100); do
    port=$(sed -n 's/^port \([0-9][0-9]*\).*/\1/p' "$1" | head -n 1)
    [ -n "$port" ] && break
    sleep 0.1
  done
  echo "$port"
}

take=$work/take.bvh state=$work/state.txt
rm -f "$take" "$work"/take.*.bvh "$state" "$state.log"
# The sender holds its first frame until the window connects, then sends the clip once.
timeout 120 "$linux/app/mocap-stream-sim" "$clip" --port 0 --rate 120 --wait --format text \
  >"$work/sender.log" 2>&1 &
sender=$!
port=$(sender_port "$work/sender.log")
[ -n "$port" ] || { fail "live window: the sender printed no port"; echo "$passed passed, $failed failed"; exit 1; }

MOCAP_TEST_STATE=$state timeout 120 "$root/third_party/wine-run.sh" "$mingw/app/mocap-viewer.exe" \
  --no-config --size 1280x720 --panels all --connect "127.0.0.1:$port" --record "$take" \
  --duration 12 >"$work/viewer.log" 2>&1 &
viewer=$!
# What the window reports, every 0.2 s while it runs; the picture once frames are recorded.
shot_taken=0
while kill -0 "$viewer" 2>/dev/null; do
  if [ -f "$state" ]; then
    line=$(cat "$state" 2>/dev/null)
    echo "$line" >>"$state.log"
    recorded=$(sed -n 's/.* recorded=\([0-9]*\).*/\1/p' <<<"$line")
    if [ "$shot_taken" = 0 ] && [ "${recorded:-0}" -gt 200 ]; then
      DISPLAY=$display import -window root "$shot" 2>>"$work/import.log" && shot_taken=1
    fi
  fi
  sleep 0.2
done
wait "$viewer"; code=$?
wait "$sender" 2>/dev/null; sender=""

if [ "$code" -ne 0 ]; then
  fail "live window: mocap-viewer.exe exited $code: $(tr -d '\r' <"$work/viewer.log" | tail -n 3 | tr '\n' ' ')"
else
  pass "live window: mocap-viewer.exe ran its window for 12 s and exited 0"
fi
# The counters moved: several different received counts seen while the window ran.
counts=$(sed -n 's/.* received=\([0-9]*\).*/\1/p' "$state.log" 2>/dev/null | sort -un | wc -l)
last=$(sed -n 's/.* received=\([0-9]*\).*/\1/p' "$state.log" 2>/dev/null | sort -n | tail -n 1)
if [ "$counts" -ge 3 ] && [ "${last:-0}" -gt 0 ]; then
  pass "live window: the window's frame counter moved ($counts values seen, up to $last frames)"
else
  fail "live window: the window's frame counter did not move ($counts values, last ${last:-none})"
fi
values_of() { "$linux/app/mocap-viewer" --export-angles "$2.csv" "$1" >/dev/null && cut -d, -f3- "$2.csv" >"$2"; }
if [ ! -f "$take" ]; then
  fail "live window: no take at $take"
elif ! values_of "$clip" "$work/expected" || ! values_of "$take" "$work/got"; then
  fail "live window: the take does not read back"
elif ! cmp -s "$work/expected" "$work/got"; then
  fail "live window: the take differs: $(wc -l <"$work/got") rows, $(wc -l <"$work/expected") sent"
else
  pass "live window: the take is exact ($(($(wc -l <"$work/got") - 1)) frames, every value as sent)"
fi

# Ctrl+C ends a headless take cleanly: SIGINT to the Wine process, which Wine raises as the
# console's CTRL_C_EVENT (stream/platform/interrupt.cpp's handler); exit 0, the take closed
# with its Frames: count equal to its motion lines.
ctrlc=$work/ctrl-c.bvh
rm -f "$ctrlc" "$work/ctrl-c.sender.log"
timeout 90 "$linux/app/mocap-stream-sim" "$clip" --port 0 --rate 120 --loop >"$work/ctrl-c.sender.log" 2>&1 &
sender=$!
port=$(sender_port "$work/ctrl-c.sender.log")
"$root/third_party/wine-run.sh" "$mingw/app/mocap-viewer.exe" --headless --connect "127.0.0.1:$port" \
  --record "$ctrlc" >"$work/ctrl-c.log" 2>&1 &
recorder=$!  # wine-run.sh execs wine64, which becomes mocap-viewer.exe: the same pid
( sleep 60; kill "$recorder" 2>/dev/null ) &
watchdog=$!
for _ in $(seq 300); do  # until the take has frames on disk
  [ "$(sed -n 's/^Frames: *\([0-9]*\).*/\1/p' "$ctrlc" 2>/dev/null)" -gt 0 ] 2>/dev/null && break
  sleep 0.1
done
sleep 1
kill -INT "$recorder"
wait "$recorder"; code=$?
kill "$watchdog" "$sender" 2>/dev/null; wait "$sender" 2>/dev/null; sender=""
header=$(sed -n 's/^Frames: *\([0-9]*\).*/\1/p' "$ctrlc" 2>/dev/null)
lines=$(awk 'f{n++} /^Frame Time:/{f=1} END{print n+0}' "$ctrlc" 2>/dev/null)
if [ "$code" -eq 0 ] && [ "${header:-0}" -gt 0 ] && [ "$header" = "$lines" ] &&
   "$linux/app/mocap-viewer" --info "$ctrlc" >/dev/null 2>&1; then
  pass "live window: Ctrl+C ends a headless take cleanly (exit 0, $header frames, Frames: matches)"
else
  fail "live window: Ctrl+C: exit $code, Frames: ${header:-none}, $lines motion lines: $(tr -d '\r' <"$work/ctrl-c.log" | tail -n 2 | tr '\n' ' ')"
fi
[ "$shot_taken" = 1 ] && echo "window picture: $shot"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

#!/usr/bin/env bash
# Cross-OS loopback tests: the Windows programs (cross-built, run under Wine) against the
# Linux ones, over real TCP on 127.0.0.1.
#   windows sender -> linux recorder   mocap-stream-sim.exe serves a clip, Linux
#                                      mocap-viewer --headless --record records it
#   linux sender -> windows recorder   mocap-stream-sim serves it, mocap-viewer.exe records
# Each take is read back on Linux (--export-angles) and must hold exactly the clip's values,
# frame for frame (the frame and time columns aside: a recorder measures the rate itself).
# Usage: cross_os_test.sh LINUX_BUILD MINGW_BUILD [CLIP.bvh]. Prints one line per test and
# closes with "N passed, N failed".
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
linux=${1:?usage: cross_os_test.sh LINUX_BUILD MINGW_BUILD [CLIP.bvh]}
mingw=${2:?usage: cross_os_test.sh LINUX_BUILD MINGW_BUILD [CLIP.bvh]}
clip=${3:-$root/assets/demo.bvh}
wine_run=$root/third_party/wine-run.sh
work=$mingw/tests/output/cross-os
mkdir -p "$work"
passed=0
failed=0

# The clip's values as the Linux reader sees them: every column after frame and time.
values_of() {  # values_of FILE.bvh OUT.values
  "$linux/app/mocap-viewer" --export-angles "$2.csv" "$1" >/dev/null && cut -d, -f3- "$2.csv" >"$2"
}

# serve_and_record NAME FORMAT SENDER RECORDER: starts the sender (port 0: it prints the
# port), records from it into NAME.bvh, and compares the take with the clip.
serve_and_record() {
  local name=$1 format=$2 sender=$3 recorder=$4
  local out=$work/$name.bvh log=$work/$name.log
  rm -f "$out" "$work/$name".*.bvh "$log" "$log.sender"
  # The sender holds its first frame until a client connects, sends the clip once, exits.
  # Every program runs under `timeout`: nothing here can outlive its test.
  timeout 90 $sender "$clip" --port 0 --rate 1000 --wait --format "$format" >"$log.sender" 2>&1 &
  local sender_pid=$! port="" i
  for i in $(seq 600); do  # up to 60 s: a fresh Wine prefix starts slowly
    port=$(sed -n 's/^port \([0-9][0-9]*\).*/\1/p' "$log.sender" | head -n 1)
    [ -n "$port" ] && break
    kill -0 "$sender_pid" 2>/dev/null || break
    sleep 0.1
  done
  local ok=1 why=""
  if [ -z "$port" ]; then
    ok=0; why="the sender printed no port"
  else
    timeout 60 $recorder --headless --connect "127.0.0.1:$port" --record "$out" --duration 4 >"$log" 2>&1 ||
      { ok=0; why="the recorder exited $?: $(tr -d '\r' <"$log" | tail -n 3 | tr '\n' ' ')"; }
  fi
  # A sender still waiting for a client (the recorder never connected) is stopped.
  for i in $(seq 100); do kill -0 "$sender_pid" 2>/dev/null || break; sleep 0.1; done
  kill "$sender_pid" 2>/dev/null
  wait "$sender_pid" 2>/dev/null || { [ $ok -eq 1 ] && ok=0 && why="the sender exited non-zero"; }
  if [ $ok -eq 1 ]; then
    if [ ! -f "$out" ]; then ok=0; why="no take at $out"
    elif ! values_of "$clip" "$work/$name.expected" || ! values_of "$out" "$work/$name.got"; then
      ok=0; why="the take does not read back: $(tail -n 1 "$work/$name.got.csv" 2>/dev/null)"
    elif ! cmp -s "$work/$name.expected" "$work/$name.got"; then
      ok=0
      why="values differ: $(wc -l <"$work/$name.got") rows recorded, $(wc -l <"$work/$name.expected") expected"
    fi
  fi
  local frames
  frames=$(($(wc -l <"$work/$name.got" 2>/dev/null || echo 1) - 1))
  if [ $ok -eq 1 ]; then
    passed=$((passed + 1)); echo "PASS $name ($format): $frames frames, every value exact"
  else
    failed=$((failed + 1)); echo "FAIL $name ($format): $why"
  fi
}

for f in "$linux/app/mocap-viewer" "$linux/app/mocap-stream-sim" \
         "$mingw/app/mocap-viewer.exe" "$mingw/app/mocap-stream-sim.exe"; do
  [ -x "$f" ] || { echo "FAIL cross-os: $f is not built"; echo "0 passed, 1 failed"; exit 1; }
done

for format in text binary; do
  serve_and_record "windows-sender-to-linux-recorder-$format" "$format" \
    "$wine_run $mingw/app/mocap-stream-sim.exe" "$linux/app/mocap-viewer"
  serve_and_record "linux-sender-to-windows-recorder-$format" "$format" \
    "$linux/app/mocap-stream-sim" "$wine_run $mingw/app/mocap-viewer.exe"
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

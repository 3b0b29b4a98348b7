#!/usr/bin/env bash
# The golden scenes (tests/wine/golden_scenes.txt) rendered by the Windows mocap-viewer.exe
# under Wine on an Xvfb display (its offscreen context is an invisible window: Wine's OpenGL,
# Mesa llvmpipe), each checked against the Linux baseline by the golden tests' own rule
# (mocap_golden_compare, a Linux program of LINUX_BUILD). Prints one line per scene and
# closes with "N passed, N failed, N skipped".
#   golden_scenes_test.sh LINUX_BUILD MINGW_BUILD
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
linux=${1:?usage: golden_scenes_test.sh LINUX_BUILD MINGW_BUILD}
mingw=${2:?usage: golden_scenes_test.sh LINUX_BUILD MINGW_BUILD}
viewer=$mingw/app/mocap-viewer.exe
compare=$linux/tests/mocap_golden_compare
shared=${MOCAP_SHARED_DATA:-$root/../shared/data}/bvh
work=$mingw/tests/output/wine-golden
mkdir -p "$work"
passed=0 failed=0 skipped=0
for f in "$viewer" "$compare"; do
  [ -x "$f" ] || { echo "FAIL wine golden: $f is not built"; echo "0 passed, 1 failed, 0 skipped"; exit 1; }
done

# A display of its own, large enough for the biggest scene's invisible window.
display=""
for n in $(seq 140 180); do
  [ -e "/tmp/.X$n-lock" ] || { display=:$n; break; }
done
Xvfb "$display" -screen 0 1920x1200x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null' EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
export MOCAP_WINE_DISPLAY=$display
# Wine's desktop belongs to its server and takes its size from the first display it met; a
# server that ran programs without a display (the ctest run) has a 1024x768 one, which clips
# the windows. So this prefix's server is stopped: the next program starts one on this display.
WINEPREFIX=${WINEPREFIX:-$mingw/wineprefix} /usr/lib/wine/wineserver -k 2>/dev/null
WINEPREFIX=${WINEPREFIX:-$mingw/wineprefix} timeout 20 /usr/lib/wine/wineserver -w 2>/dev/null

while IFS='|' read -r name args; do
  case $name in ''|\#*) continue ;; esac
  if [[ $args == *@SHARED@* && ! -d $shared ]]; then
    skipped=$((skipped + 1)); echo "SKIP $name: no shared recordings at $shared"; continue
  fi
  args=${args//@DEMO@/$root/assets/demo.bvh}
  args=${args//@SHARED@/$shared}
  png=$work/$name.png
  rm -f "$png" "$work/$name.diff.png"
  output=(--screenshot "$png")
  [[ $args == sheet\ * ]] && { output=(--contact-sheet "$png"); args=${args#sheet }; }
  # shellcheck disable=SC2086  # the options are words
  if ! timeout 120 "$root/third_party/wine-run.sh" "$viewer" --headless "${output[@]}" $args \
      >"$work/$name.log" 2>&1; then
    failed=$((failed + 1))
    echo "FAIL $name: mocap-viewer.exe exited non-zero: $(tr -d '\r' <"$work/$name.log" | tail -n 2 | tr '\n' ' ')"
    continue
  fi
  if verdict=$("$compare" "$root/tests/golden/baselines/$name.png" "$png" "$work/$name.diff.png" 2>&1); then
    passed=$((passed + 1)); echo "PASS $name: $verdict"
  else
    failed=$((failed + 1)); echo "FAIL $name: $verdict (diff: $work/$name.diff.png)"
  fi
done <"$here/golden_scenes.txt"
echo "$passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]

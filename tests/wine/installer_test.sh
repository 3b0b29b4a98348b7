#!/usr/bin/env bash
# The Windows installer: `cpack -G NSIS` and `cpack -G ZIP` in the mingw build, then the
# installer run silently (/S /D=DIR) under wine64 in a fresh prefix of its own: the installed
# program's --info and a headless screenshot (an Xvfb display), the Start-menu entry and the
# .bvh association in the registry, then the silent uninstaller, which must leave no program
# files and no uninstall entry behind. Prints one line per test, then "N passed, N failed".
#   installer_test.sh MINGW_BUILD
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mingw=$(cd "${1:?usage: installer_test.sh MINGW_BUILD}" && pwd)
work=$mingw/tests/output/wine-installer
wine=/usr/lib/wine/wine64
wineserver=/usr/lib/wine/wineserver
passed=0 failed=0
pass() { passed=$((passed + 1)); echo "PASS $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit; }
rm -rf "$work" && mkdir -p "$work"

version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$mingw/CMakeCache.txt")
installer=$mingw/mocap-viewer-$version-win64.exe
zip=$mingw/mocap-viewer-$version-win64.zip
rm -f "$installer" "$zip"
if (cd "$mingw" && timeout 300 cpack -G NSIS && timeout 120 cpack -G ZIP) >"$work/cpack.log" 2>&1 &&
   [ -f "$installer" ] && [ -f "$zip" ]; then
  pass "installer: cpack made $(basename "$installer") ($(du -k "$installer" | cut -f1) KB) and $(basename "$zip")"
else
  fail "installer: cpack failed: $(tail -n 3 "$work/cpack.log" | tr '\n' ' ')"; finish
fi
if file "$installer" | grep -q "PE32+"; then pass "installer: the installer is a 64-bit program (PE32+)"
else fail "installer: not a 64-bit program: $(file -b "$installer")"; fi
listing=$(unzip -l "$zip" 2>&1)  # whole, not piped into grep -q (pipefail and SIGPIPE)
if grep -q "bin/mocap-viewer.exe" <<<"$listing" && grep -q "bin/mocap-stream-sim.exe" <<<"$listing"; then
  pass "installer: the ZIP holds bin/mocap-viewer.exe and bin/mocap-stream-sim.exe"
else fail "installer: the ZIP lacks the programs"; fi

export WINEPREFIX=$work/prefix WINEDEBUG=-all WINEDLLOVERRIDES="mscoree=;mshtml="
display=""
for n in $(seq 221 260); do [ -e "/tmp/.X$n-lock" ] || { display=:$n; break; }; done
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap '"$wineserver" -k 2>/dev/null; kill $xvfb 2>/dev/null; wait 2>/dev/null' EXIT
unset DISPLAY
timeout 120 "$wine" wineboot --init >/dev/null 2>&1
dest='C:\Programs\mocap-viewer'
dir=$WINEPREFIX/drive_c/Programs/mocap-viewer
# NSIS wants /D=... last and unquoted.
timeout 120 "$wine" "$installer" /S "/D=$dest" >"$work/install.log" 2>&1
timeout 60 "$wineserver" -w
if [ -x "$dir/bin/mocap-viewer.exe" ] && [ -f "$dir/bin/mocap-stream-sim.exe" ] && [ -f "$dir/Uninstall.exe" ]; then
  pass "installer: /S /D=$dest installed bin/mocap-viewer.exe, bin/mocap-stream-sim.exe and Uninstall.exe"
else
  fail "installer: nothing installed in $dir: $(ls -R "$WINEPREFIX/drive_c" 2>/dev/null | grep -i mocap | head -n 3 | tr '\n' ' ')"; finish
fi
menu=$(find "$WINEPREFIX/drive_c" -path '*Start Menu*' -iname 'mocap-viewer*.lnk' | head -n 1)
[ -n "$menu" ] && pass "installer: a Start-menu entry (${menu#"$WINEPREFIX"/drive_c/})" ||
  fail "installer: no Start-menu entry"
reg=$WINEPREFIX/system.reg  # Wine's HKLM; strings escaped as in a .reg file
if grep -qF 'mocap-viewer.exe\" \"%1\"' "$reg" && grep -qF '[Software\\Classes\\.bvh]' "$reg"; then
  pass "installer: .bvh opens with the installed mocap-viewer.exe (HKLM\\Software\\Classes)"
else fail "installer: no .bvh association in the registry"; fi
grep -qF 'Uninstall\\mocap-viewer]' "$reg" &&
  pass "installer: an uninstall entry in Apps (HKLM ...\\Uninstall\\mocap-viewer)" ||
  fail "installer: no uninstall entry"

info=$(timeout 60 "$wine" "$dir/bin/mocap-viewer.exe" --info "$root/assets/demo.bvh" 2>&1 | tr -d '\r')
grep -q '^joints: 59$' <<<"$info" && pass "installer: the installed program's --info reads the demo clip" ||
  fail "installer: --info said: $(head -n 3 <<<"$info" | tr '\n' ' ')"
shot=$work/installed.png
DISPLAY=$display timeout 120 "$wine" "$dir/bin/mocap-viewer.exe" --headless --screenshot "$shot" \
  --size 640x360 "$root/assets/demo.bvh" >"$work/shot.log" 2>&1
if [ -s "$shot" ] && file "$shot" | grep -q "PNG image data, 640 x 360"; then
  pass "installer: the installed program's headless screenshot ($shot)"
else fail "installer: no screenshot: $(tr -d '\r' <"$work/shot.log" | tail -n 2 | tr '\n' ' ')"; fi

timeout 120 "$wine" "$dir/Uninstall.exe" /S >"$work/uninstall.log" 2>&1
timeout 60 "$wineserver" -w
left=$(find "$dir" -type f 2>/dev/null | head -n 5)
if [ -z "$left" ]; then pass "installer: the silent uninstall left no program files"
else fail "installer: files left after the uninstall: $(tr '\n' ' ' <<<"$left")"; fi
if grep -qF 'Uninstall\\mocap-viewer]' "$reg" || grep -qF 'mocap-viewer.bvh' "$reg"; then
  fail "installer: registry entries left after the uninstall"
else pass "installer: the uninstall entry and the .bvh association are gone"; fi
finish

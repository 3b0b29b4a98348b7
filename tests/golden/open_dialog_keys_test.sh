#!/usr/bin/env bash
# The Open dialog driven from the keyboard alone, in the real mocap-viewer window under its
# own Xvfb, by xdotool like a person: Ctrl+O opens it with the keys in the path field;
# typing a folder and Enter opens that folder (not "is a directory"); Down and Enter go into
# a subfolder; Backspace goes back up; Down and Enter open a file; Esc closes the dialog
# (then B reaches the viewer again). Checked in the settings the viewer saves on quit: the
# file opened (recent.0) and the panels (bones toggled by B only once the dialog is gone).
# Usage: open_dialog_keys_test.sh MOCAP_VIEWER OUTPUT_DIR CLIP.bvh
set -euo pipefail
viewer=$1
out=$2
clip=$3
for tool in Xvfb xdotool; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool is not installed (third_party/install-deps.sh)"; exit 1; }
done
dir=$(mktemp -d "$out/open-dialog.XXXXXX")
mkdir -p "$dir/takes/inner"
cp "$clip" "$dir/takes/a.bvh"
cp "$clip" "$dir/takes/inner/c.bvh"
display=""
for n in $(seq 161 230); do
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

# A short tap, as a person types (the viewer's input queue counts a tap shorter than a
# frame), then time for the frames to act on it on a loaded machine.
press() {
  xdotool key "$1"
  sleep 0.8
}

cd "$dir"
ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0 \
  "$viewer" --config "$dir/settings.ini" --size 1280x720 --panels status,menu > viewer.log 2>&1 &
viewer_pid=$!
for _ in $(seq 100); do xdotool search --name mocap-viewer > /dev/null 2>&1 && break; sleep 0.1; done
sleep 4                                 # the first frames (shader compile, a loaded machine)
xdotool mousemove 1000 120 click 1      # no window manager: a click gives the window the keys
sleep 0.5
press ctrl+o                           # the dialog, the keys in its path field
sleep 1
xdotool type --delay 120 "$dir/takes"
sleep 1
press Return                            # a folder typed: the browser opens it
[ -n "${MOCAP_SHOT:-}" ] && import -window root "$MOCAP_SHOT" || true
press Down                              # inner/ (folders first)
press Return                            # into inner/
press BackSpace                         # back to takes/, on inner/
press Down                              # a.bvh
press Return                            # opens it
sleep 3
press ctrl+o
press Escape                            # closes the dialog
press b                                 # the viewer has the keys again: bones on
sleep 0.5
press q
for _ in $(seq 100); do kill -0 "$viewer_pid" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$viewer_pid" 2> /dev/null; then echo "FAIL: Q did not quit"; cat viewer.log; exit 1; fi
wait "$viewer_pid" || { echo "FAIL: mocap-viewer exited $?"; cat viewer.log; exit 1; }
viewer_pid=""
recent=$(grep -E '^recent\.0 *=' settings.ini | sed 's/^recent\.0 *= *//' || true)
panels=$(grep -E '^panels *=' settings.ini | tr -d ' ' || true)
echo "opened: $recent; $panels"
[ "$recent" = "$dir/takes/a.bvh" ] ||
  { echo "FAIL: opened '$recent', want $dir/takes/a.bvh (folder typed, Down, Enter, Backspace, Down, Enter)"; cat viewer.log; exit 1; }
case "$panels" in
  *bones*) ;;
  *) echo "FAIL: B after Esc did not reach the viewer ('$panels'): Esc left the dialog open"; exit 1 ;;
esac
echo "PASS: the Open dialog works from the keyboard"

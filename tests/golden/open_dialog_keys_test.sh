#!/usr/bin/env bash
# The Open dialog driven from the keyboard alone, in the real mocap-viewer window under its
# own Xvfb, by xdotool like a person: Ctrl+O opens it with the keys in the path field;
# typing a folder and Enter opens that folder (not "is a directory"); Down and Enter go into
# a subfolder; Backspace goes back up; Down and Enter open a file; Esc closes the dialog
# (then B reaches the viewer again). Checked in the settings the viewer saves on quit: the
# file opened (recent.0) and the panels (bones toggled by B only once the dialog is gone).
# Each key waits for the window to report the state it leads to (MOCAP_TEST_STATE), so the
# test does not depend on the frame rate or on how loaded the machine is.
# Usage: open_dialog_keys_test.sh MOCAP_VIEWER OUTPUT_DIR CLIP.bvh
set -euo pipefail
viewer=$1
out=$2
clip=$3
. "$(dirname "$0")/window_session.sh"
open_display open-dialog 161 230
mkdir -p "$dir/takes/inner"
cp "$clip" "$dir/takes/a.bvh"
cp "$clip" "$dir/takes/inner/c.bvh"

# Every step waits for the state the window reports ($MOCAP_TEST_STATE: one line, rewritten
# after each frame whose state changed) instead of sleeping a guessed time: the machine may
# run the window at 2 fps or at 60, and a key sent before the window can take it (not yet
# focused, the path field not yet active, a file still loading) would be lost or land
# elsewhere.
key() { xdotool key "$1"; }

cd "$dir"
MOCAP_TEST_STATE="$state_file" ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0 \
  "$viewer" --config "$dir/settings.ini" --size 1280x720 --panels status,menu > viewer.log 2>&1 &
viewer_pid=$!
wait_for "the first frame" 'focused='
# No window manager: the pointer over the window gives it the keys. Moved there until the
# window reports the mouse where it is (then X delivers its events to it), then a click.
for _ in $(seq 100); do
  xdotool mousemove 990 110 mousemove 1000 120
  sleep 0.3
  grep -q 'mouse=1000,120 ' "$state_file" 2> /dev/null && break
done
wait_for "the window sees the mouse" 'focused=1 mouse=1000,120 '
xdotool click 1
key ctrl+o
wait_for "Ctrl+O: the dialog with the keys in its path field" 'dialog=open' 'typing=1'
xdotool type --delay 60 "$dir/takes"
key Return
wait_for "a typed folder and Enter open it in the browser" "folder=$dir/takes " 'typing=1'
[ -n "${MOCAP_SHOT:-}" ] && import -window root "$MOCAP_SHOT" || true
key Down
wait_for "Down: the first entry (folders first)" 'highlight=inner( |$)' 'typing=0'
key Return
wait_for "Enter on a folder goes into it" "folder=$dir/takes/inner "
key BackSpace
wait_for "Backspace: back up, on the folder just left" "folder=$dir/takes " 'highlight=inner( |$)'
key Down
wait_for "Down: the file" 'highlight=a\.bvh'
key Return
wait_for "Enter on a file opens it" 'dialog=closed' 'loading=0' 'source=.*a\.bvh'
key ctrl+o
wait_for "Ctrl+O again" 'dialog=open'
key Escape
wait_for "Esc closes the dialog" 'dialog=closed'
key b                                   # the viewer has the keys again: bones on
wait_for "B after Esc reaches the viewer" 'panels=[a-z,]*bones'
key q
for _ in $(seq 300); do kill -0 "$viewer_pid" 2> /dev/null || break; sleep 0.1; done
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

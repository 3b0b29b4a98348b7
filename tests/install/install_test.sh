#!/bin/sh
# CTest "install": cmake --install of the build into a temporary prefix, then the installed
# programs run from there (--help, --info, a headless screenshot and clip, the sender), the
# desktop entry validated, the man pages rendered, the bash completion completing, and the
# MIME package compiled by update-mime-database into a *.bvh glob.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
clip="$src/assets/demo.bvh"
prefix="$tmp/prefix"

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/mocap-viewer bin/mocap-stream-sim share/applications/mocap-viewer.desktop \
         share/icons/hicolor/scalable/apps/mocap-viewer.svg share/mime/packages/mocap-viewer.xml \
         share/man/man1/mocap-viewer.1 share/man/man1/mocap-stream-sim.1 \
         share/bash-completion/completions/mocap-viewer \
         share/bash-completion/completions/mocap-stream-sim; do
  [ -s "$prefix/$f" ] || fail "$f not installed"
  echo "installed $f"
done
[ -x "$prefix/bin/mocap-viewer" ] || fail "mocap-viewer is not executable"

cd "$tmp"  # nothing of the build or source tree on the way: the installed programs alone
V="$prefix/bin/mocap-viewer"
"$V" --help | grep -q -- "--contact-sheet" || fail "--help lacks --contact-sheet"
"$V" --info "$clip" | grep -q "^frames: 480$" || fail "--info"
"$V" --headless --screenshot shot.png --size 320x180 "$clip" > /dev/null || fail "screenshot"
[ -s shot.png ] || fail "no screenshot"
"$V" --headless --video clip.mp4 --size 160x90 --range 0:9 "$clip" > /dev/null 2>&1 || fail "--video"
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 clip.mp4)
[ "$frames" = 10 ] || fail "the installed --video wrote $frames frames, not 10"
"$prefix/bin/mocap-stream-sim" "$clip" --port 0 --frames 5 --rate 500 > sim.log 2>&1 || { cat sim.log; fail "mocap-stream-sim"; }
echo "ran the installed mocap-viewer and mocap-stream-sim"

desktop-file-validate "$prefix/share/applications/mocap-viewer.desktop" || fail "desktop-file-validate"
grep -q "^MimeType=text/x-bvh;$" "$prefix/share/applications/mocap-viewer.desktop" || fail "no MimeType"
for page in mocap-viewer mocap-stream-sim; do
  out=$(MANWIDTH=100 man -l "$prefix/share/man/man1/$page.1" 2>&1) || fail "man $page"
  echo "$out" | grep -q "^NAME" || fail "man $page has no NAME"
done
MANWIDTH=100 man -l "$prefix/share/man/man1/mocap-viewer.1" 2>/dev/null | grep -q -- "--video" || fail "man page lacks --video"
# The man page lists exactly the options --help lists.
"$V" --help | grep -o -- '--[a-z][a-z-]*' | sort -u > help-flags
MANWIDTH=200 man -l "$prefix/share/man/man1/mocap-viewer.1" 2>/dev/null | grep -o -- '--[a-z][a-z-]*' | sort -u > man-flags
missing=$(comm -23 help-flags man-flags | tr '\n' ' ')
[ -z "$missing" ] || fail "options in --help but not in the man page: $missing"

completion="$prefix/share/bash-completion/completions/mocap-viewer"
words=$(bash -c '. "$1"; COMP_WORDS=(mocap-viewer --camera s); COMP_CWORD=2; _mocap_viewer; echo "${COMPREPLY[*]}"' _ "$completion")
[ "$words" = "side" ] || fail "completing --camera s gave '$words'"
words=$(bash -c '. "$1"; COMP_WORDS=(mocap-viewer --vi); COMP_CWORD=1; _mocap_viewer; echo "${COMPREPLY[*]}"' _ "$completion")
[ "$words" = "--video" ] || fail "completing --vi gave '$words'"
echo "completion: --camera s -> side, --vi -> --video"

cp -r "$prefix/share/mime" mime
update-mime-database mime || fail "update-mime-database"
grep -q "text/x-bvh:\*\.bvh" mime/globs2 || fail "no *.bvh glob in the compiled MIME database"
echo "PASS"

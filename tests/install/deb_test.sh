#!/bin/sh
# CTest "deb": cpack -G DEB from the build, its control fields (Depends from dpkg-shlibdeps:
# the Debian libraries the programs link), then the package unpacked with dpkg-deb -x into a
# temporary folder: its files, the desktop entry (desktop-file-validate, MimeType), the MIME
# entry (*.bvh), the man pages, and the unpacked mocap-viewer run.
# Usage: deb_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

(cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/out" > cpack.log 2>&1) ||
  { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
deb=$(ls "$tmp"/out/*.deb)
echo "built $(basename "$deb")"
dpkg-deb -f "$deb" Package Version Architecture Section Depends
[ "$(dpkg-deb -f "$deb" Package)" = mocap-viewer ] || fail "package name"
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libc6 libstdc++6 libglfw3 libosmesa6 libavcodec59 libavformat59 libswscale6 libavutil57; do
  echo "$depends" | grep -q "$lib" || fail "Depends lacks $lib: $depends"
done

root="$tmp/root"
dpkg-deb -x "$deb" "$root"
for f in usr/bin/mocap-viewer usr/bin/mocap-stream-sim usr/share/applications/mocap-viewer.desktop \
         usr/share/icons/hicolor/scalable/apps/mocap-viewer.svg \
         usr/share/mime/packages/mocap-viewer.xml usr/share/man/man1/mocap-viewer.1 \
         usr/share/man/man1/mocap-stream-sim.1 usr/share/bash-completion/completions/mocap-viewer; do
  [ -s "$root/$f" ] || fail "$f not in the package"
done
dpkg-deb -c "$deb" | grep -q "build\|_CPack" && fail "build paths in the package"
desktop="$root/usr/share/applications/mocap-viewer.desktop"
desktop-file-validate "$desktop" || fail "desktop-file-validate"
grep -q "^Exec=mocap-viewer %f$" "$desktop" || fail "Exec line"
grep -q "^MimeType=text/x-bvh;$" "$desktop" || fail "MimeType"
grep -q "^Icon=mocap-viewer$" "$desktop" || fail "Icon"
mkdir "$tmp/mime" && cp -r "$root/usr/share/mime/packages" "$tmp/mime/"
update-mime-database "$tmp/mime" || fail "update-mime-database"
grep -q "text/x-bvh:\*\.bvh" "$tmp/mime/globs2" || fail "no *.bvh glob"
grep -q "HIERARCHY" "$tmp/mime/magic" || fail "no HIERARCHY magic"
"$root/usr/bin/mocap-viewer" --info "$src/assets/demo.bvh" | grep -q "^frames: 480$" ||
  fail "the packaged mocap-viewer --info"
echo "PASS"

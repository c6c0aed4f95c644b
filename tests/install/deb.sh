#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` in the build makes geofig_<version>_amd64.deb
# whose Depends name the run-time libraries and fonts, and which, unpacked into
# a scratch root, runs.
set -euo pipefail
build=$(cd "${1:?usage: deb.sh BUILD_DIR SOURCE_DIR}" && pwd)
source_dir=$(cd "${2:?}" && pwd)
work=$build/test-output/deb
rm -rf "$work"
mkdir -p "$work"
fail() { echo "deb: FAIL: $*"; exit 1; }
command -v dpkg-deb >/dev/null || { echo "deb: no dpkg-deb here; skipped"; exit 77; }

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out") >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/out/geofig_*_amd64.deb 2>/dev/null | head -1)
[ -n "$deb" ] || { ls "$work/out"; fail "no geofig_<version>_amd64.deb"; }
depends=$(dpkg-deb -f "$deb" Depends)
for need in libosmesa6 libegl1 libgl1-mesa-dri fonts-lmodern libassimp libyaml-cpp libfreetype libdeflate; do
  case $depends in *"$need"*) ;; *) fail "Depends lacks $need: $depends" ;; esac
done
dpkg-deb -x "$deb" "$work/root"
for f in usr/bin/geofig usr/lib/cmake/geofig/geofigConfig.cmake usr/share/bash-completion/completions/geofig; do
  [ -e "$work/root/$f" ] || fail "the package has no /$f"
done
version=$("$work/root/usr/bin/geofig" --version)
[ "$version" = "geofig $(dpkg-deb -f "$deb" Version)" ] || fail "version '$version' is not the package's"
(cd / && "$work/root/usr/bin/geofig" render "$source_dir/scenes/dual-basis.yaml" -o "$work/dual-basis.png" >/dev/null) ||
  fail "the unpacked geofig does not render"
echo "deb: ok ($(basename "$deb"), $(du -k "$deb" | cut -f1) KiB; Depends: $depends)"

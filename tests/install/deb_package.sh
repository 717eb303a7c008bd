#!/usr/bin/env bash
# Builds the Debian package of the build tree (cpack -G DEB) into a temporary folder and checks
# what it holds and which packages it depends on.
# Usage: deb_package.sh BUILD_DIR WORK_DIR
set -euo pipefail
BUILD=$(readlink -f "$1")
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
(cd "$BUILD" && cpack -G DEB -B "$WORK" >"$WORK/cpack.log") || { cat "$WORK/cpack.log"; exit 1; }
DEB=$(ls "$WORK"/neurohex_*.deb)
PREFIX=$(grep -m1 '^CMAKE_INSTALL_PREFIX:' "$BUILD/CMakeCache.txt" | cut -d= -f2)
dpkg-deb -c "$DEB" | awk '{print $NF}' >"$WORK/files.txt"
for f in bin/neurohex lib/libneurohex_control.a include/neurohex/reservoir/esn.hpp \
         lib/cmake/neurohex/neurohexConfig.cmake share/neurohex/plots/fig3.py; do
  grep -qx "\.$PREFIX/$f" "$WORK/files.txt" || { echo "$DEB lacks $PREFIX/$f"; exit 1; }
done
grep -q "dist-packages/neurohex/__init__.py" "$WORK/files.txt" \
  || { echo "$DEB lacks the Python module"; exit 1; }
DEPENDS=$(dpkg-deb -f "$DEB" Depends)
for p in libmujoco-dev libeigen3-dev python3-matplotlib ffmpeg libyaml-cpp0.7; do
  grep -q "$p" <<<"$DEPENDS" || { echo "Depends lacks $p: $DEPENDS"; exit 1; }
done
echo "deb package: $(basename "$DEB"), $(wc -l <"$WORK/files.txt") entries; Depends: $DEPENDS"

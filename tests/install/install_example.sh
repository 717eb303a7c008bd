#!/usr/bin/env bash
# Installs the build tree into a temporary prefix (cmake --install), then configures, builds and
# runs the out-of-tree example project examples/cpp against it through find_package(neurohex),
# and checks the installed binary and Python module work from that prefix alone.
# Usage: install_example.sh BUILD_DIR SOURCE_DIR CXX_COMPILER WORK_DIR
set -euo pipefail
BUILD=$(readlink -f "$1")
SRC=$(readlink -f "$2")
CXX=$3
WORK=$4
PREFIX="$WORK/prefix"
rm -rf "$WORK"
mkdir -p "$WORK"

cmake --install "$BUILD" --prefix "$PREFIX" >"$WORK/install.log"
test -x "$PREFIX/bin/neurohex" || { echo "no $PREFIX/bin/neurohex"; exit 1; }
for lib in core reservoir cpg sim render control experiment report sweep; do
  test -f "$PREFIX/lib/libneurohex_$lib.a" || { echo "libneurohex_$lib.a not installed"; exit 1; }
done
test -f "$PREFIX/include/neurohex/control/controller.hpp"
test -f "$PREFIX/share/neurohex/plots/fig3.py"

# The binary on PATH, found by name alone.
PATH="$PREFIX/bin:/usr/bin:/bin" neurohex --help >"$WORK/help.txt"
grep -q reproduce "$WORK/help.txt"

# The Python module where that prefix's Debian python3 looks (lib/python3.X/dist-packages).
PYDIR=$(ls -d "$PREFIX"/lib/python3*/dist-packages 2>/dev/null | head -n1 || true)
if [ -n "$PYDIR" ]; then
  (cd "$WORK" && PYTHONPATH="$PYDIR" /usr/bin/python3 -c \
    "import neurohex, sys; assert neurohex.__file__.startswith(sys.argv[1]), neurohex.__file__" "$PYDIR")
fi

# The example project, out of the source tree, against the installed package only.
cmake -S "$SRC/examples/cpp" -B "$WORK/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  >"$WORK/configure.log" || { cat "$WORK/configure.log"; exit 1; }
cmake --build "$WORK/example" >"$WORK/build.log" || { cat "$WORK/build.log"; exit 1; }
"$WORK/example/reservoir_series" | tee "$WORK/reservoir.txt"
grep -q "held-out NRMSE" "$WORK/reservoir.txt"
"$WORK/example/controller_frames" | tee "$WORK/controller.txt"
grep -q "R1 targets" "$WORK/controller.txt"
echo "install example: installed into $PREFIX, examples/cpp built and ran against it"

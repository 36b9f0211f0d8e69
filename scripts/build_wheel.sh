#!/usr/bin/env bash
# Builds a binary wheel of openflipper and repairs it with auditwheel, so the
# shared libraries it needs (OpenMesh, Embree, TBB, meshoptimizer, libepoxy,
# libpng, ...) travel inside it under openflipper.libs/. The GL driver stays
# the system's (libEGL/libGL/libOpenGL/libGLX/libGLdispatch from libglvnd:
# the vendor's or Mesa's), and the Qt desktop app is left out (OF_BUILD_APP=OFF;
# build from source with Qt 6 for it).
#
#   bash scripts/build_wheel.sh [OUT_DIR]      # default dist/; prints the repaired wheel's path last
#
# The wheel's platform tag (manylinux_2_X) is the oldest glibc its libraries
# allow; auditwheel says which. Environment: PYTHON (default .venv/bin/python,
# then python3) with the build requirements (scripts/requirements-dev.txt),
# CMAKE_BUILD_PARALLEL_LEVEL (default 2).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$root/dist}" && cd "${1:-$root/dist}" && pwd)
python=${PYTHON:-$root/.venv/bin/python}
[ -x "$python" ] || python=$(command -v python3)
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
raw=$out/raw
rm -rf "$raw" && mkdir -p "$raw"
cd "$root"
# build/wheel is kept between runs (incremental); no tests, no app in a wheel.
# At the depth of the install's build/<wheel tag>, so the compiles ccache
# holds from `pip install .` serve it (same flags, same relative paths).
"$python" -m pip wheel . --no-deps --no-build-isolation -w "$raw" \
  -C build-dir=build/wheel -C cmake.define.OF_BUILD_TESTS=OFF -C cmake.define.OF_BUILD_APP=OFF
wheel=$(ls "$raw"/openflipper-*.whl)
"$python" -m auditwheel show "$wheel"
# The libraries the plug-ins load are found through their RUNPATH ($ORIGIN/../lib), which auditwheel follows.
"$python" -m auditwheel repair "$wheel" -w "$out" \
  --exclude libEGL.so.1 --exclude libGL.so.1 --exclude libOpenGL.so.0 --exclude libGLX.so.0 --exclude libGLdispatch.so.0
rm -rf "$raw"
ls -t "$out"/openflipper-*manylinux*.whl | head -1

#!/usr/bin/env bash
# Installs dependencies, then builds and installs openflipper into .venv
# (C++ core, plug-ins, Python module). Incremental: the CMake build folder
# build/<wheel tag> is kept between runs, and ccache caches compiles.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
export PATH=$root/.venv/bin:$PATH
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
# Paths relative to the checkout's parent in ccache's keys: the wheel's build
# (scripts/build_wheel.sh, build/wheel) reuses these compiles.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
cd "$root"
pip install -q --no-build-isolation .

#!/usr/bin/env bash
# Installs dependencies, then builds and installs openflipper into .venv
# (C++ core, plug-ins, Python module). Incremental: the CMake build folder
# build/<wheel tag> is kept between runs, and ccache caches compiles.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
export PATH=$root/.venv/bin:$PATH
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
cd "$root"
pip install -q --no-build-isolation .

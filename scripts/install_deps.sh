#!/usr/bin/env bash
# Installs what openflipper needs on a fresh Debian 12 machine: the apt
# packages (OpenMesh 9, GLM, GoogleTest, meshoptimizer, EGL/epoxy, Qt 6...)
# and a venv at .venv with the Python build and test dependencies.
# Idempotent: does nothing that is already done.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

apt_packages=(
  build-essential cmake ninja-build ccache pkg-config
  libopenmesh-dev libopenmesh-apps libglm-dev libgtest-dev libmeshoptimizer-dev libfast-float-dev
  libepoxy-dev libegl-dev libgbm-dev libgl1-mesa-dri libegl-mesa0 libpng-dev libembree-dev libtbb-dev libeigen3-dev
  libusb-1.0-0 libspnav-dev linux-libc-dev
  nlohmann-json3-dev zlib1g-dev libxxhash-dev libsleef-dev libnanoflann-dev
  qt6-base-dev qt6-tools-dev xvfb xauth cppcheck clang libclang-rt-14-dev
  chromium chromium-driver   # tests_py/test_viewer_frontend.py: the notebook viewer in JupyterLab, headless
)
missing=()
for p in "${apt_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing apt packages: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

venv=$root/.venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
stamp=$venv/.deps-stamp
reqs=$root/scripts/requirements-dev.txt
if [ ! -f "$stamp" ] || [ "$reqs" -nt "$stamp" ]; then
  "$venv/bin/pip" install -q --upgrade pip
  "$venv/bin/pip" install -q -r "$reqs"
  touch "$stamp"
fi

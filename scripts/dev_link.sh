#!/usr/bin/env bash
# Development shortcut: links the build tree's compiled parts (_core, lib/,
# plugins/) into python/openflipper so `PYTHONPATH=python` uses them without
# reinstalling. The real install path is `pip install .` (scripts/install.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
pkg=$root/python/openflipper
for item in "$build"/pkg/openflipper/_core*.so "$build/pkg/openflipper/lib" "$build/pkg/openflipper/plugins"; do
  ln -sfn "$item" "$pkg/$(basename "$item")"
done
ln -sfn "$root/plugins_py" "$pkg/plugins_py"
echo "linked $build into $pkg"

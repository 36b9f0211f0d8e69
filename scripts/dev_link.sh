#!/usr/bin/env bash
# Development shortcut: builds a runnable package in <build>/pydev/openflipper
# from the Python sources (symlinked) and the build tree's compiled parts,
# so `PYTHONPATH=<build>/pydev` runs without reinstalling. Each developer
# build dir gets its own copy. The real install is `pip install .`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
dst=$build/pydev/openflipper
mkdir -p "$dst"
find "$dst" -maxdepth 1 -type l -delete
for item in "$root"/python/openflipper/*; do
  name=$(basename "$item")
  case "$name" in _core*|lib|plugins|plugins_py|__pycache__) continue ;; esac
  ln -sfn "$item" "$dst/$name"
done
for item in "$build"/pkg/openflipper/_core*.so "$build"/pkg/openflipper/_core.pyi "$build/pkg/openflipper/lib" "$build/pkg/openflipper/plugins"; do
  [ -e "$item" ] && ln -sfn "$item" "$dst/$(basename "$item")"
done
ln -sfn "$root/plugins_py" "$dst/plugins_py"
echo "PYTHONPATH=$build/pydev"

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
# Entry points (the pytest plug-in) as an installed package would have them.
meta=$build/pydev/openflipper-0.0.dev0.dist-info
mkdir -p "$meta"
printf 'Metadata-Version: 2.1\nName: openflipper\nVersion: 0.0.dev0\n' >"$meta/METADATA"
python3 - "$root/pyproject.toml" "$meta/entry_points.txt" <<'PY'
import sys, tomllib
eps = tomllib.load(open(sys.argv[1], "rb"))["project"].get("entry-points", {})
with open(sys.argv[2], "w") as out:
    for group, items in eps.items():
        out.write(f"[{group}]\n" + "".join(f"{k} = {v}\n" for k, v in items.items()) + "\n")
PY
echo "PYTHONPATH=$build/pydev"

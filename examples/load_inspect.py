"""Loading and inspecting: files of every kind, what info() tells, and how a bad file is refused.

    python examples/load_inspect.py DATA_DIR      # DATA_DIR: ../shared/data
"""
from __future__ import annotations

import sys
from pathlib import Path

import openflipper as of


def main(data: Path) -> None:
    scene = of.Scene()
    # One call per file; the format follows the extension (the file plug-ins say which they read).
    for rel in ("meshes/bunny.off", "meshes/horse_quad.obj", "pointclouds/kitten.xyz", "volume/bunny_tet.mesh"):
        path = data / rel
        if not path.exists():
            continue
        obj = scene.load(path)
        info = obj.info()                       # a dict: counts, bbox, and what the type knows (genus, volume...)
        counts = ", ".join(f"{k} {info[k]}" for k in ("vertices", "faces", "cells") if k in info)
        print(f"{rel}: {obj.type_name}, {counts}")
    mesh = scene.find("bunny.off")
    print(f"bunny: genus {mesh.info()['genus']}, bbox {tuple(round(c, 3) for c in mesh.info()['bbox'][1])}")
    # A file that cannot be read raises FileFormatError naming the file and the problem; nothing is added.
    bad = next(iter(sorted((data / "malformed").glob("*.off"))), None)
    if bad is not None:
        try:
            scene.load(bad)
        except of.FileFormatError as exc:
            print(f"refused {bad.name}: {str(exc).splitlines()[0][:100]}")
    print(f"scene holds {len(scene.objects)} objects: {[o.name for o in scene.objects]}")


if __name__ == "__main__":
    main(Path(sys.argv[1]))

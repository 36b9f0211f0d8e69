"""Volume meshes: load a tet mesh, inspect it, extract and save its boundary,
cut it, color it by quality, convert it, and replay the session.

    python examples/volume_mesh.py [OUT_DIR] [MESH]

MESH defaults to ../shared/data/volume/bunny_tet.mesh beside the repository.
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

import openflipper as of

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp())
out.mkdir(parents=True, exist_ok=True)
default = Path(__file__).resolve().parents[2] / "shared" / "data" / "volume" / "bunny_tet.mesh"
path = Path(sys.argv[2]) if len(sys.argv) > 2 else default

scene = of.Scene()
vm = scene.load(path)
info = vm.info()
print(f"loaded {path.name}: a {type(vm).__name__} of {vm.n_cells} cells, {vm.n_vertices} vertices")
print(f"volume {info['volume']:.6g}, {info['inverted_cells']} inverted cells, min {info['quality']} {info['min_quality']:.3g}, "
      f"boundary {info['boundary_faces']} faces in {info['boundary_components']} component(s), manifold: {info['manifold']}")

surf = scene.plugins.volume.boundary(vm)
assert np.array_equal(surf.points, vm.points[surf.vertex_map])
scene.save(surf, out / "boundary.ply")
print(f"boundary: a {type(surf).__name__} of {surf.n_faces} faces, saved to boundary.ply")

center = vm.points.mean(axis=0)
counts = scene.plugins.volume.cut(vm, plane=(tuple(center), (1, 0, 0)))
print(f"cut through the center: {counts['kept']} kept, {counts['cut']} cut, {counts['removed']} removed")
scene.plugins.volume.color_by_quality(vm)
print(f"cells colored by {vm.colored_by}")

for ext in ("msh", "vtk", "ovmb"):
    scene.save(vm, out / f"volume.{ext}")
    back = scene.load(out / f"volume.{ext}")
    print(f"volume.{ext}: cells read back identical: {np.array_equal(back.cells, vm.cells)}")

replayed = of.Scene()
replayed.replay(scene.script_log())
again = replayed.object(vm.id)
print(f"replayed: same cut plane: {again.cut_plane == vm.cut_plane}, same colors: {np.array_equal(again.cell_colors, vm.cell_colors)}")

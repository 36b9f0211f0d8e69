"""Every selection metaphor on a mesh: toggle, surface and volume lasso, sphere, flood fill, boundary,
component; each recorded as explicit indices and drawn in red.

    python examples/selection_metaphors.py DATA_DIR OUTPUT_DIR
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import openflipper as of


def main(data: Path, out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    scene = of.Scene()
    mesh = scene.load(data / "meshes" / "mesh_with_border.off")    # a mesh with a boundary
    view = scene.view(240, 180)
    view.draw_mode = "smooth+wireframe+selection"
    view.view_all()
    center = (120, 90)
    lo, hi = (np.array(c) for c in mesh.info()["bbox"])
    radius = 0.15 * np.linalg.norm(hi - lo)                       # object units: 15% of the diagonal
    lasso = [(60, 40), (180, 40), (180, 140), (60, 140)]
    # (metaphor, primitive, arguments): window pixels for points and lassos, object units for radii.
    cases = [("toggle", "face", dict(point=center)),
             ("surface_lasso", "face", dict(polygon=lasso)),         # only what the eye sees
             ("volume_lasso", "vertex", dict(polygon=lasso)),        # everything inside the outline's prism
             ("sphere", "vertex", dict(point=center, radius=radius)),
             ("flood_fill", "face", dict(point=center, max_angle=20)),
             ("boundary", "edge", dict(point=(0, 0))),               # the boundary loop nearest the click's hit
             ("component", "face", dict(point=center))]
    print("metaphors of a TriangleMesh:", scene.selectors()["TriangleMesh"]["face"])
    for metaphor, primitive, kwargs in cases:
        scene.plugins.selection.clear_selection(mesh)
        if metaphor == "boundary":
            kwargs = dict(point=_point_near_boundary(scene, mesh, view))
        chosen = scene.select(mesh, metaphor, primitive, view=view, **kwargs)
        of.write_png(str(out / f"{metaphor}.png"), view.snapshot())
        print(f"{metaphor:13s} {primitive:6s} -> {len(chosen):4d} selected; logged as "
              f"{scene.script_log()[-1].split('(')[0]}")


def _point_near_boundary(scene, mesh, view):
    """A window point on a face at the border: project a boundary vertex's face centroid."""
    from collections import Counter

    edges = Counter(tuple(sorted(e)) for f in mesh.faces for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])))
    border = {v for e, n in edges.items() if n == 1 for v in e}
    face = next(f for f in mesh.faces if border & set(f.tolist()))
    x, y, _ = view.camera.project(mesh.points[face].mean(axis=0))
    return (x, y)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]))

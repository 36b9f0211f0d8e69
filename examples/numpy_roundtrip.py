"""numpy round trips: build a mesh from arrays, edit it through views (no copies), read it back.

    python examples/numpy_roundtrip.py
"""
from __future__ import annotations

import numpy as np

import openflipper as of


def main() -> None:
    scene = of.Scene()
    # A 2x2-quad grid as two triangles per quad: points (n, 3) float64, faces (f, 3) int.
    xs, ys = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 1, 3))
    points = np.c_[xs.ravel(), ys.ravel(), np.zeros(9)]
    quads = [(i + 3 * j, i + 1 + 3 * j, i + 4 + 3 * j, i + 3 + 3 * j) for j in range(2) for i in range(2)]
    faces = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
    mesh = scene.add(of.TriangleMesh.from_arrays(points, faces))
    print(f"built: {mesh.n_vertices} vertices, {mesh.n_faces} faces, {mesh.n_edges} edges")

    # mesh.points is a view of the mesh's own storage: writing it edits the mesh.
    view = mesh.points
    view[4, 2] = 0.5                                   # lift the middle vertex
    mesh.update(of.Update.GEOMETRY)                    # announce it: normals, the log, the renderer follow
    print(f"middle vertex lifted: z = {mesh.points[4, 2]}, shares memory: {np.shares_memory(view, mesh.points)}")

    # Selections are writable bool masks; algorithms and the log read them.
    mesh.selection.vertices[[0, 8]] = True
    mesh.update(of.Update.SELECTION)
    print(f"selected vertices: {np.flatnonzero(mesh.selection.vertices).tolist()}")

    # Faces and normals come back as arrays; a copy of the points survives later edits.
    saved = mesh.points.copy()
    mesh.set_points(saved * 2)                         # replaces all points (a recorded command)
    print(f"faces equal: {np.array_equal(mesh.faces, faces)}, scaled: {np.allclose(mesh.points, 2 * saved)}")
    print(f"normal of the lifted vertex: {np.round(mesh.vertex_normals[4], 3).tolist()}")

    # The whole session replays from its log into a fresh scene, bit for bit.
    again = of.Scene()
    again.replay(scene.script_log())
    print(f"replayed points identical: {np.array_equal(again.objects[0].points, mesh.points)}")


if __name__ == "__main__":
    main()

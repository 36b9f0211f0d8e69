"""Small meshes built in code for the integrity tests (issue 18)."""
from __future__ import annotations

import numpy as np

import openflipper as of


def grid_points_faces(n: int, bump: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """An n x n vertex grid, curved by `bump`, of 2 (n-1)^2 triangles."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    pts = np.c_[x.ravel(), y.ravel(), bump * np.sin(3 * x.ravel()) * np.cos(2 * y.ravel())]
    i = np.arange(n * n).reshape(n, n)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel()
    return pts, np.r_[np.c_[a, b, d], np.c_[a, d, c]]


def grid_mesh(n: int, bump: float = 0.1) -> of.TriangleMesh:
    return of.TriangleMesh.from_arrays(*grid_points_faces(n, bump))


def arrays_of(obj) -> dict[str, bytes | None]:
    """The arrays of a mesh or point cloud as bytes, by name; of any other type, its whole encoded data (its
    type's encode hook: arrays as dtype, shape and bytes, and the attributes)."""
    if not isinstance(obj, (of.PointCloud, of.TriangleMesh, of.PolyMesh)):
        encoded = of._core._type_encode(obj)
        out = {n: (str(a.dtype), a.shape, np.ascontiguousarray(a).tobytes()) for n, a in encoded["arrays"].items()}
        out["attributes"] = repr(sorted(encoded["attributes"].items()))
        return out
    if isinstance(obj, of.PointCloud):
        names = ["points", "normals", "colors", "radii"]
        out = {n: None if getattr(obj, n) is None else np.asarray(getattr(obj, n)).tobytes() for n in names}
        out["selection.vertices"] = np.asarray(obj.selection.vertices).tobytes()
        return out
    faces = ["faces"] if isinstance(obj, of.TriangleMesh) else ["face_offsets", "face_indices"]
    names = ["points", *faces, "vertex_normals", "face_normals", "vertex_colors", "face_colors"]
    out = {n: None if getattr(obj, n) is None else np.asarray(getattr(obj, n)).tobytes() for n in names}
    for part in ("vertices", "edges", "halfedges", "faces"):
        out["selection." + part] = np.asarray(getattr(obj.selection, part)).tobytes()
    return out


def assert_replay_matches(scene: of.Scene) -> None:
    """Replaying the scene's commands in a fresh scene gives the same objects, bit for bit."""
    again = of.Scene()
    again.replay(scene.commands())
    assert again.ids() == scene.ids()
    for a, b in zip(scene.objects, again.objects):
        assert a.type_name == b.type_name and a.name == b.name
        assert arrays_of(a) == arrays_of(b), a

"""GPU picking through id buffers: the same answer as the CPU ray cast, from the rasterizer.

Two renders of the view with the "pick_objects" and "pick_faces" renderers
(plug-in render_picking) write object id + 1 and drawn primitive + 1 as
RGBA8 colors; the drawn triangle maps back to its face through the GPU
cache. The hit point comes from the depth buffer, the nearest vertex and
edge and the barycentrics from that point in the hit triangle. Other types
(volume meshes, B-spline surfaces, primitives) get their object from the id
buffers and their elements from their type's selector at that point, as
``view.pick`` gives them (a volume mesh's face, vertex, edge and
``elements["cell"]``). Only triangles and points are drawn into the id
buffers: types drawn as lines (a Python Polyline) are picked by the CPU ray
cast (``view.pick``).
"""
from __future__ import annotations

import numpy as np

from . import _core
from .picking import PickResult, single_viewport, view_args


def _decode(img: np.ndarray) -> np.ndarray:
    """(H, W, 4) uint8 -> (H, W) int64 id (0 = nothing)."""
    c = img.astype(np.int64)
    return c[..., 0] | (c[..., 1] << 8) | (c[..., 2] << 16) | (c[..., 3] << 24)


def id_buffers(view) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(object ids, primitive ids, depth) of a whole View: (H, W) int64, -1 where nothing, and float32 depth."""
    saved = [(vp, vp.renderer, vp.draw_mode, vp.post_processors, vp.background) for vp in view.viewports]
    samples = view.samples
    try:
        view.samples = 0  # ids must not be blended across pixels
        for vp, *_ in saved:
            vp.post_processors = []
            vp.background = (0.0, 0.0, 0.0, 0.0)
            vp.draw_mode = "points" if vp.draw_mode == "points" else "flat"
            vp.renderer = "pick_objects"
        objects = _decode(view.snapshot()) - 1
        for vp, *_ in saved:
            vp.renderer = "pick_faces"
        img, depth = view.snapshot(depth=True)
        primitives = _decode(img) - 1
    finally:
        view.samples = samples
        for vp, renderer, mode, post, background in saved:
            vp.renderer, vp.draw_mode, vp.post_processors, vp.background = renderer, mode, post, background
    return objects, primitives, depth


def pick_gpu(viewport, x: float, y: float) -> PickResult | None:
    """``viewport.pick(x, y)`` answered by the GPU id buffers (needs a GL context)."""
    return pick_gpu_many(viewport, [(x, y)])[0]


def pick_gpu_many(viewport, points) -> list[PickResult | None]:
    """GPU picks of many window points of a Viewport (or a single-viewport View) from one pair of id renders."""
    viewport = single_viewport(viewport)
    points = [(float(x), float(y)) for x, y in points]
    for x, y in points:
        _core._check_window_point(x, y)
    rx, ry, rw, rh = viewport.rect
    objects, primitives, depth = (a[ry:ry + rh, rx:rx + rw] for a in id_buffers(viewport.view))
    faces_of: dict[int, np.ndarray] = {}  # object id -> drawn triangle -> face, fetched once per object
    out = []
    for x, y in points:
        i, j = int(np.floor(y)), int(np.floor(x))
        if not (0 <= i < rh and 0 <= j < rw) or objects[i, j] < 0:
            out.append(None)
            continue
        obj = viewport.scene.object(int(objects[i, j]))
        point = _unproject(viewport, x, y, float(depth[i, j]))
        if not isinstance(obj, _RESOLVED_HERE):
            out.append(_type_result(viewport, obj, x, y, point))
            continue
        if obj.id not in faces_of:
            faces_of[obj.id] = _core.gpu_triangle_faces(obj)
        if len(faces_of[obj.id]) == 0:  # drawn as points (a point cloud): the primitive is the vertex
            out.append(PickResult(obj, -1, int(primitives[i, j]), -1, tuple(point), (1.0, 0.0, 0.0)))
            continue
        out.append(_mesh_result(obj, int(faces_of[obj.id][primitives[i, j]]), point))
    return out


# Types whose drawn primitives map back to their faces or points here; the id buffers give the others'
# object, and their type's selector the elements under the point (as view.pick does).
_RESOLVED_HERE = (_core.TriangleMesh, _core.PolyMesh, _core.PointCloud)


def _type_result(viewport, obj, x: float, y: float, point: np.ndarray) -> PickResult:
    hit = _core._pick_object(obj, *view_args(viewport), x, y)
    if hit is None:  # seen at the pixel's centre, missed by the ray through (x, y) on its rim
        return PickResult(obj, -1, -1, -1, tuple(point), (1.0, 0.0, 0.0))
    return PickResult(obj, hit["face"], hit["vertex"], hit["edge"], hit["point"], hit["barycentric"], hit["halfedge"],
                      hit["t"], hit["elements"])


def _unproject(view, x: float, y: float, d: float) -> np.ndarray:
    ndc = np.array([2 * x / view.width - 1, 1 - 2 * y / view.height, 2 * d - 1, 1.0])
    p = np.linalg.solve(view.projection_matrix @ view.view_matrix, ndc)
    return p[:3] / p[3]


def _mesh_result(obj, face: int, point: np.ndarray) -> PickResult:
    """The hit of a world point on a face: vertex, edge and barycentrics found in the object's own
    coordinates (its world transform undone), the point given back in the world's."""
    local = np.linalg.solve(obj.world_transform, np.append(point, 1.0))
    local = local[:3] / local[3]
    corners = _triangle_of(obj, face, local)
    P = np.asarray(obj.points)[corners]
    bary = _barycentric(P, local)
    vertex = int(corners[int(np.argmax(bary))])
    edge = _nearest_edge(obj, face, local)
    return PickResult(obj, face, vertex, edge, tuple(point), tuple(float(b) for b in bary))


def _face_vertices(obj, face: int) -> np.ndarray:
    if hasattr(obj, "face_offsets"):
        off = np.asarray(obj.face_offsets)
        return np.asarray(obj.face_indices)[off[face]:off[face + 1]]
    return np.asarray(obj.faces)[face]


def _triangle_of(obj, face: int, point: np.ndarray) -> np.ndarray:
    """The face's triangle (its fan triangle for polygons) containing the point best."""
    v = _face_vertices(obj, face)
    if len(v) == 3:
        return v
    fans = [np.array([v[0], v[k], v[k + 1]]) for k in range(1, len(v) - 1)]
    P = np.asarray(obj.points)
    return min(fans, key=lambda t: -min(_barycentric(P[t], point)))


def _barycentric(P: np.ndarray, q: np.ndarray) -> np.ndarray:
    e0, e1, d = P[1] - P[0], P[2] - P[0], q - P[0]
    m = np.array([[e0 @ e0, e0 @ e1], [e0 @ e1, e1 @ e1]])
    b = np.linalg.lstsq(m, np.array([d @ e0, d @ e1]), rcond=None)[0]
    return np.array([1 - b.sum(), b[0], b[1]])


def _nearest_edge(obj, face: int, point: np.ndarray) -> int:
    """The face's boundary edge closest to the point (for polygons never a fan diagonal)."""
    v = _face_vertices(obj, face)
    P = np.asarray(obj.points)
    a, b = P[v], P[np.roll(v, -1)]
    t = np.clip(np.einsum("ij,ij->i", point - a, b - a) / np.maximum(np.einsum("ij,ij->i", b - a, b - a), 1e-300), 0, 1)
    k = int(np.argmin(np.linalg.norm(a + t[:, None] * (b - a) - point, axis=1)))
    return obj.edge_index(int(v[k]), int(v[(k + 1) % len(v)]))

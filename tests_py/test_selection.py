"""Selection: picking, metaphors, operations and logging, each against an
independent brute-force reference (numpy) on real meshes."""
from __future__ import annotations

import os
from collections import deque

import numpy as np
import pytest

import openflipper as of
from openflipper.selection import MatrixView

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data", "meshes")
MESHES = ["bunny.off", "armadillo.obj", "elephant-with-holes.off", "bones.off", "truck.obj"]
W, H = 320, 240


# -- camera matrices (OpenGL conventions), built here, independent of the renderer --
def look_at(eye, target, up=(0.0, 1.0, 0.0)):
    eye, target, up = (np.asarray(a, float) for a in (eye, target, up))
    f = target - eye
    f /= np.linalg.norm(f)
    r = np.cross(f, up)
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = r, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fovy, aspect, near, far):
    t = 1.0 / np.tan(np.radians(fovy) / 2)
    p = np.zeros((4, 4))
    p[0, 0], p[1, 1] = t / aspect, t
    p[2, 2], p[2, 3], p[3, 2] = (far + near) / (near - far), 2 * far * near / (near - far), -1.0
    return p


def ortho(l, r, b, t, n, f):
    p = np.eye(4)
    p[0, 0], p[1, 1], p[2, 2] = 2 / (r - l), 2 / (t - b), -2 / (f - n)
    p[:3, 3] = -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n)
    return p


def camera(scene, mesh, direction=(0.3, 0.2, 1.0), kind="perspective"):
    pts = np.asarray(mesh.points)
    lo, hi = pts.min(0), pts.max(0)
    c, d = (lo + hi) / 2, np.linalg.norm(hi - lo)
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    v = look_at(c + 1.2 * d * direction, c)
    if kind == "perspective":
        p = perspective(50, W / H, 0.05 * d, 5 * d)
    else:
        p = ortho(-0.6 * d * W / H, 0.6 * d * W / H, -0.6 * d, 0.6 * d, 0.05 * d, 5 * d)
    return MatrixView(scene, v, p, W, H)


def project(view, pts):
    """Window coordinates (x, y) and clip w of object points (identity model)."""
    mvp = view.projection_matrix @ view.view_matrix
    h = np.c_[pts, np.ones(len(pts))] @ mvp.T
    w = h[:, 3]
    x = (h[:, 0] / w + 1) * 0.5 * view.width
    y = (1 - h[:, 1] / w) * 0.5 * view.height
    return x, y, w, h[:, 2] / w


def even_odd(x, y, poly):
    poly = np.asarray(poly, float)
    inside = np.zeros(len(x), bool)
    for (ax, ay), (bx, by) in zip(poly, np.roll(poly, -1, axis=0)):
        if ay == by:
            continue
        cross = (ay > y) != (by > y)
        xs = (bx - ax) * (y - ay) / (by - ay) + ax
        inside ^= cross & (x < xs)
    return inside


def window_ray(view, x, y):
    inv = np.linalg.inv(view.projection_matrix @ view.view_matrix)
    nx, ny = 2 * x / view.width - 1, 1 - 2 * y / view.height
    a = inv @ [nx, ny, -1, 1]
    b = inv @ [nx, ny, 1, 1]
    a, b = a[:3] / a[3], b[:3] / b[3]
    return a, b - a


def ray_triangles(o, d, v0, v1, v2):
    """Möller-Trumbore against all triangles: t per triangle (inf where missed)."""
    e1, e2 = v1 - v0, v2 - v0
    p = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-300
    inv = np.where(ok, 1.0 / np.where(ok, det, 1), 0)
    s = o - v0
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = (q @ d) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1)
    return np.where(hit, t, np.inf)


def face_array(mesh):
    f = np.asarray(mesh.faces)
    assert f.ndim == 2, "these tests use triangle meshes"
    return f


def vertex_neighbors(n, faces):
    nb = [set() for _ in range(n)]
    for a, b, c in faces:
        nb[a].update((b, c))
        nb[b].update((a, c))
        nb[c].update((a, b))
    return nb


@pytest.fixture(scope="module")
def meshes():
    out = {}
    for name in MESHES:
        s = of.Scene()
        m = s.load(os.path.join(DATA, name), force_triangles=True)
        out[name] = (s, m)
    return out


def fresh(name):
    s = of.Scene()
    return s, s.load(os.path.join(DATA, name), force_triangles=True)


STAR = [(160 + 100 * np.cos(a) * (1 if k % 2 == 0 else 1), 120 + 100 * np.sin(a))
        for k, a in enumerate(np.linspace(-np.pi / 2, -np.pi / 2 + 4 * np.pi, 5, endpoint=False))]  # pentagram


# -- lassos ---------------------------------------------------------------------
@pytest.mark.parametrize("name", MESHES)
@pytest.mark.parametrize("kind", ["perspective", "ortho"])
def test_volume_lasso_matches_numpy_point_in_polygon(meshes, name, kind):
    s, m = meshes[name]
    view = camera(s, m, kind=kind)
    pts = np.asarray(m.points)
    x, y, w, _ = project(view, pts)
    ref = np.flatnonzero(even_odd(x, y, STAR) & (w > 0))
    got = of.selection._core._compute_selection(m, "volume_lasso", "vertex", view.view_matrix, view.projection_matrix,
                                                W, H, np.asarray(STAR), None, None, None)
    assert len(ref) > 50
    assert len(np.setxor1d(ref, got)) <= 2  # only points within rounding of the outline may differ
    # faces by centroid
    f = face_array(m)
    cx, cy, cw, _ = project(view, pts[f].mean(axis=1))
    fref = np.flatnonzero(even_odd(cx, cy, STAR) & (cw > 0))
    fgot = of.selection._core._compute_selection(m, "volume_lasso", "face", view.view_matrix, view.projection_matrix,
                                                 W, H, np.asarray(STAR), None, None, None)
    assert len(np.setxor1d(fref, fgot)) <= 2


def test_even_odd_rule_leaves_pentagram_center_out(meshes):
    s, m = meshes["bunny.off"]
    view = camera(s, m)
    pts = np.asarray(m.points)
    x, y, _, _ = project(view, pts)
    center = (np.hypot(x - 160, y - 120) < 15)
    got = np.zeros(m.n_vertices, bool)
    got[s.select(m, "volume_lasso", "vertex", view=view, polygon=STAR)] = True
    assert center.any() and not got[center].any()
    s.plugins.selection.clear_selection(m)


@pytest.mark.parametrize("name", ["bunny.off", "armadillo.obj", "elephant-with-holes.off", "truck.obj"])
def test_surface_lasso_matches_brute_force_depth_test(meshes, name):
    s, m = meshes[name]
    view = camera(s, m)
    pts = np.asarray(m.points)
    f = face_array(m)
    v0, v1, v2 = pts[f[:, 0]], pts[f[:, 1]], pts[f[:, 2]]
    x, y, w, z = project(view, pts)
    cand = np.flatnonzero(even_odd(x, y, STAR) & (w > 0))
    got = np.zeros(m.n_vertices, bool)
    got[of.selection._core._compute_selection(m, "surface_lasso", "vertex", view.view_matrix, view.projection_matrix,
                                              W, H, np.asarray(STAR), None, None, None)] = True
    assert not got[np.setdiff1d(np.arange(m.n_vertices), cand)].any()  # visible subset of the volume lasso
    inv = np.linalg.inv(view.projection_matrix @ view.view_matrix)
    diag = np.linalg.norm(pts.max(0) - pts.min(0))
    rng = np.random.default_rng(4)
    sample = rng.choice(cand, size=min(120, len(cand)), replace=False)
    mismatch = 0
    for i in sample:
        ndc = np.array([2 * x[i] / W - 1, 1 - 2 * y[i] / H, -1, 1])
        near = inv @ ndc
        d = near[:3] / near[3] - pts[i]
        t = ray_triangles(pts[i], d, v0, v1, v2)
        tnear = 1e-4 * diag / np.linalg.norm(d)
        visible = bool(-1 <= z[i] <= 1) and not np.any((t >= tnear) & (t <= 1))
        mismatch += visible != got[i]
    assert got[sample].any() and not got[sample].all() or name == "truck.obj"
    assert mismatch <= max(2, len(sample) // 50)


# -- picking ---------------------------------------------------------------------
@pytest.mark.parametrize("name", MESHES)
def test_pick_matches_brute_force_ray_triangle(meshes, name):
    s, m = meshes[name]
    view = camera(s, m)
    pts = np.asarray(m.points)
    f = face_array(m)
    v0, v1, v2 = pts[f[:, 0]], pts[f[:, 1]], pts[f[:, 2]]
    hits = 0
    for px in np.linspace(0.3 * W, 0.7 * W, 7) + 0.5:
        for py in np.linspace(0.3 * H, 0.7 * H, 5) + 0.5:
            o, d = window_ray(view, px, py)
            t = ray_triangles(o, d, v0, v1, v2)
            t[(t < 0) | (t > 1)] = np.inf
            hit = view.pick(px, py)
            if not np.isfinite(t.min()):
                assert hit is None
                continue
            assert hit is not None and hit.object.id == m.id
            hits += 1
            assert abs(hit.t - t.min()) < 1e-4 * max(1.0, t.min())
            if hit.face != int(np.argmin(t)):  # a tie on a shared edge: same depth
                assert abs(t[hit.face] - t.min()) < 1e-4
            b = np.asarray(hit.barycentric)
            assert abs(b.sum() - 1) < 1e-6 and (b > -1e-5).all()
            p = np.asarray(hit.point)
            assert np.linalg.norm(p - (o + t.min() * d)) < 1e-4 * np.linalg.norm(d)
            corners = f[hit.face]
            assert hit.vertex == corners[np.argmin(np.linalg.norm(pts[corners] - p, axis=1))]
    assert hits > 5


def test_pick_empty_space_and_transform(meshes):
    s, m = fresh("bunny.off")
    view = camera(s, m)
    assert view.pick(1.0, 1.0) is None
    hit = view.pick(W / 2, H / 2)
    m.transform = np.array([[1, 0, 0, 0.0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    moved = np.eye(4)
    moved[0, 3] = 1000.0
    m.transform = moved
    assert view.pick(W / 2, H / 2) is None
    m.transform = np.eye(4)
    assert view.pick(W / 2, H / 2).face == hit.face


# -- region metaphors -------------------------------------------------------------
def center_hit(s, m, view):
    hit = view.pick(W / 2 + 0.25, H / 2 + 0.25)
    assert hit is not None
    return hit


@pytest.mark.parametrize("name", ["bunny.off", "armadillo.obj", "elephant-with-holes.off"])
def test_sphere_matches_bfs_within_radius(meshes, name):
    s, m = meshes[name]
    view = camera(s, m)
    pts = np.asarray(m.points)
    f = face_array(m)
    hit = center_hit(s, m, view)
    r = 0.15 * np.linalg.norm(pts.max(0) - pts.min(0))
    p = np.asarray(hit.point)
    inside = np.linalg.norm(pts - p, axis=1) <= r
    nb = vertex_neighbors(len(pts), f)
    seen = set(int(v) for v in f[hit.face] if inside[v])
    q = deque(seen)
    while q:
        v = q.popleft()
        for w_ in nb[v]:
            if inside[w_] and w_ not in seen:
                seen.add(w_)
                q.append(w_)
    got = of.selection._core._compute_selection(m, "sphere", "vertex", view.view_matrix, view.projection_matrix, W, H,
                                                None, (W / 2 + 0.25, H / 2 + 0.25), r, None)
    assert sorted(seen) == got.tolist()
    region = np.zeros(len(pts), bool)
    region[list(seen)] = True
    fgot = of.selection._core._compute_selection(m, "sphere", "face", view.view_matrix, view.projection_matrix, W, H,
                                                 None, (W / 2 + 0.25, H / 2 + 0.25), r, None)
    assert np.flatnonzero(region[f].all(axis=1)).tolist() == fgot.tolist()


def face_adjacency(f):
    edge_faces = {}
    for i, tri in enumerate(f):
        for k in range(3):
            a, b = int(tri[k]), int(tri[(k + 1) % 3])
            edge_faces.setdefault((min(a, b), max(a, b)), []).append(i)
    adj = [[] for _ in range(len(f))]
    for fs in edge_faces.values():
        if len(fs) == 2:
            adj[fs[0]].append(fs[1])
            adj[fs[1]].append(fs[0])
    return adj


@pytest.mark.parametrize("name,angle", [("bunny.off", 25.0), ("truck.obj", 10.0), ("bones.off", 40.0)])
def test_flood_fill_matches_bfs_with_angle_test(meshes, name, angle):
    s, m = meshes[name]
    view = camera(s, m)
    pts = np.asarray(m.points)
    f = face_array(m)
    n = np.cross(pts[f[:, 1]] - pts[f[:, 0]], pts[f[:, 2]] - pts[f[:, 0]])
    n /= np.maximum(np.linalg.norm(n, axis=1), 1e-300)[:, None]
    hit = center_hit(s, m, view)
    adj = face_adjacency(f)
    c = np.cos(np.radians(angle))
    seen = {hit.face}
    q = deque([hit.face])
    while q:
        a = q.popleft()
        for b in adj[a]:
            if b not in seen and n[a] @ n[b] >= c:
                seen.add(b)
                q.append(b)
    got = of.selection._core._compute_selection(m, "flood_fill", "face", view.view_matrix, view.projection_matrix, W, H,
                                                None, (W / 2 + 0.25, H / 2 + 0.25), None, angle)
    ref = np.array(sorted(seen))
    assert len(np.setxor1d(ref, got)) <= max(1, len(ref) // 1000)  # only angles at the limit may round differently


def boundary_loops(f):
    nxt = {}
    directed = set()
    for tri in f:
        for k in range(3):
            directed.add((int(tri[k]), int(tri[(k + 1) % 3])))
    for a, b in directed:
        if (b, a) not in directed:
            nxt[b] = a  # boundary halfedge b->a (opposite of the face's a->b)
    loops, seen = [], set()
    for start in nxt:
        if start in seen:
            continue
        loop, v = [], start
        while v not in seen:
            seen.add(v)
            loop.append(v)
            v = nxt[v]
        loops.append(loop)
    return loops


def test_boundary_matches_halfedge_walk(meshes):
    s, m = meshes["elephant-with-holes.off"]
    pts = np.asarray(m.points)
    f = face_array(m)
    loops = boundary_loops(f)
    assert len(loops) >= 2
    found = 0
    for direction in [(0.3, 0.2, 1.0), (-1, 0.2, 0.3), (0.2, -1, 0.1), (1, 0.3, -0.5), (0, 0.2, -1)]:
        view = camera(s, m, direction=direction)
        hit = view.pick(W / 2 + 0.25, H / 2 + 0.25)
        if hit is None:
            continue
        p = np.asarray(hit.point)

        def dist(loop):
            a, b = pts[loop], pts[np.roll(loop, -1)]
            ab = b - a
            t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0, 1)
            return np.linalg.norm(a + ab * t[:, None] - p, axis=1).min()

        ref = sorted(min(loops, key=dist))
        got = of.selection._core._compute_selection(m, "boundary", "vertex", view.view_matrix, view.projection_matrix,
                                                    W, H, None, (W / 2 + 0.25, H / 2 + 0.25), None, None)
        assert got.tolist() == ref
        found += 1
    assert found >= 3


def test_component_matches_union_find(meshes):
    s, m = meshes["bones.off"]
    f = face_array(m)
    parent = list(range(m.n_vertices))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b, c in f:
        for u, v in ((a, b), (b, c)):
            ru, rv = find(int(u)), find(int(v))
            if ru != rv:
                parent[ru] = rv
    roots = np.array([find(int(a)) for a in f[:, 0]])
    assert len(set(roots.tolist())) > 1
    view = camera(s, m)
    hit = center_hit(s, m, view)
    ref = np.flatnonzero(roots == roots[hit.face])
    got = of.selection._core._compute_selection(m, "component", "face", view.view_matrix, view.projection_matrix,
                                                W, H, None, (W / 2 + 0.25, H / 2 + 0.25), None, None)
    assert got.tolist() == ref.tolist()


# -- modes, operations, logging ------------------------------------------------------
def test_modes_and_replay_reproduce_masks():
    s, m = fresh("bunny.off")
    view = camera(s, m)
    s.select(m, "volume_lasso", "vertex", view=view, polygon=STAR)
    s.select(m, "surface_lasso", "face", view=view, polygon=[(100, 60), (220, 60), (220, 180), (100, 180)])
    s.select(m, "sphere", "face", view=view, point=(160.25, 120.25), radius=0.02, mode="deselect")
    s.select(m, "toggle", "edge", view=view, point=(150.5, 110.5), mode="toggle")
    s.select(m, "flood_fill", "halfedge", view=view, point=(160.25, 120.25), max_angle=20)
    s.plugins.selection.grow_face_selection(m)
    s.plugins.selection.invert_vertex_selection(m)
    s.plugins.selection.convert_selection(m, "face", "edge")
    sel = m.selection
    sel.vertices = np.arange(m.n_vertices) % 7 == 0  # a direct write is recorded too
    log = s.script_log()
    assert any("select_vertices(obj=scene.object(1), indices=of.array('int64'" in line for line in log)
    assert not any("polygon" in line or "lasso" in line for line in log)
    s2 = of.Scene()
    s2.replay(log)
    m2 = s2.object(m.id)
    for part in ("vertices", "edges", "halfedges", "faces"):
        assert np.array_equal(getattr(m2.selection, part), getattr(m.selection, part)), part


def test_select_toggle_deselect_direct_functions():
    s, m = fresh("bunny.off")
    sp = s.plugins.selection
    sp.select_vertices(m, [1, 2, 3])
    sp.toggle_vertices(m, [3, 4])
    sp.deselect_vertices(m, [1])
    assert np.flatnonzero(m.selection.vertices).tolist() == [2, 4]
    sp.select_all(m, "face")
    assert m.selection.faces.all()
    sp.invert_selection(m, "face")
    assert not m.selection.faces.any()
    sp.clear_selection(m)
    assert not m.selection.vertices.any()


def test_grow_shrink_convert_match_references():
    s, m = fresh("bunny.off")
    f = face_array(m)
    sp = s.plugins.selection
    sp.select_faces(m, [10, 500, 501])
    before = m.selection.faces.copy()
    sp.grow_face_selection(m)
    vsel = np.zeros(m.n_vertices, bool)
    vsel[f[before].ravel()] = True
    assert np.array_equal(m.selection.faces, vsel[f].any(axis=1))
    sp.shrink_face_selection(m)
    grown = vsel[f].any(axis=1)
    # shrink = not grow(not S)
    vin = np.zeros(m.n_vertices, bool)
    vin[f[~grown].ravel()] = True
    assert np.array_equal(m.selection.faces, grown & ~vin[f].any(axis=1))
    assert (m.selection.faces >= before).all()
    sp.convert_selection(m, "face", "vertex")
    vref = np.zeros(m.n_vertices, bool)
    vref[f[m.selection.faces].ravel()] = True
    assert np.array_equal(m.selection.vertices, vref)
    sp.convert_selection(m, "vertex", "face")
    assert np.array_equal(m.selection.faces, vref[f].all(axis=1))
    sp.select_vertices(m, [0])
    sp.grow_vertex_selection(m)
    nb = vertex_neighbors(m.n_vertices, f)
    assert set(np.flatnonzero(m.selection.vertices)) >= nb[0] | {0}


def test_delete_and_new_object_from_selection():
    s, m = fresh("bunny.off")
    nf = m.n_faces
    sp = s.plugins.selection
    sp.select_faces(m, list(range(100)))
    part = sp.new_object_from_selection(m, "face")
    assert part.n_faces == 100 and part.id != m.id
    sp.delete_selection(m, "face")
    assert m.n_faces == nf - 100
    assert not m.selection.faces.any()
    s2 = of.Scene()
    s2.replay(s.script_log())
    assert s2.object(m.id).n_faces == nf - 100 and s2.object(part.id).n_faces == 100


# -- point clouds ------------------------------------------------------------------
def test_point_cloud_selector():
    s = of.Scene()
    rng = np.random.default_rng(1)
    pts = rng.random((2000, 3))
    pc = s.add(of.PointCloud.from_arrays(pts) if hasattr(of.PointCloud, "from_arrays") else _pc(pts))
    view = MatrixView(s, look_at((0.5, 0.5, 3), (0.5, 0.5, 0.5)), perspective(40, W / H, 0.1, 10), W, H)
    x, y, w, _ = project(view, pts)
    idx = s.select(pc, "volume_lasso", "vertex", view=view, polygon=STAR)
    assert idx.tolist() == np.flatnonzero(even_odd(x, y, STAR) & (w > 0)).tolist()
    assert np.flatnonzero(pc.selection.vertices).tolist() == idx.tolist()
    i = int(np.argmin(np.hypot(x - 160, y - 120)))
    hit = view.pick(x[i], y[i])
    assert hit is not None and hit.vertex == i and hit.object.id == pc.id
    r = 0.2
    got = s.select(pc, "sphere", "vertex", view=view, point=(x[i], y[i]), radius=r, mode="deselect")
    assert got.tolist() == np.flatnonzero(np.linalg.norm(pts - pts[i], axis=1) <= r).tolist()
    with pytest.raises(ValueError, match="flood_fill"):
        s.select(pc, "flood_fill", "vertex", view=view, point=(x[i], y[i]))
    with pytest.raises(ValueError, match="no primitive type 'face'"):
        s.select(pc, "toggle", "face", view=view, point=(x[i], y[i]))


def test_point_clouds_and_meshes_share_one_vocabulary(data_dir):
    """points, n_vertices, selection.vertices and the primitive "vertex" mean the same on every type (README)."""
    s = of.Scene()
    pts = np.random.default_rng(2).random((50, 3))
    pc = s.add(of.PointCloud.from_arrays(pts))
    mesh = s.load(data_dir / "meshes" / "bunny.off")
    for obj, n in ((pc, 50), (mesh, 3485)):
        assert obj.n_vertices == len(obj.points) == len(obj.selection.vertices) == obj.info()["vertices"] == n
        assert "vertex" in s.selectors()[obj.type_name]
        s.plugins.selection.select_vertices(obj, [1, 3])
        assert np.flatnonzero(obj.selection.vertices).tolist() == [1, 3]
    assert s.selectors()["PointCloud"] == {"vertex": ["toggle", "sphere", "volume_lasso"]}
    assert not any(hasattr(pc, old) for old in ("n_points", "selection_mask"))
    mask = np.zeros(50, bool)
    mask[[7, 9]] = True
    pc.selection.vertices = mask  # assigning a mask is logged and replays
    s2 = of.Scene()
    s2.replay(s.script_log())
    assert np.flatnonzero(s2.object(pc.id).selection.vertices).tolist() == [7, 9]


def _pc(pts):
    pc = of.PointCloud()
    pc.set_points(pts)
    return pc


# -- bad input ----------------------------------------------------------------------
def test_bad_input_raises_and_leaves_selection_unchanged():
    s, m = fresh("bunny.off")
    view = camera(s, m)
    sp = s.plugins.selection
    sp.select_vertices(m, [5, 6])
    before = [getattr(m.selection, p).copy() for p in ("vertices", "edges", "faces")]
    nlog = len(s.script_log())
    with pytest.raises(ValueError, match="at least 3"):
        s.select(m, "volume_lasso", "vertex", view=view, polygon=[(0, 0), (10, 10)])
    with pytest.raises(ValueError, match="degenerate"):
        s.select(m, "volume_lasso", "vertex", view=view, polygon=[(0, 0), (10, 10), (20, 20), (30, 30)])
    with pytest.raises(IndexError, match=f"{m.n_vertices}"):
        sp.select_vertices(m, [1, m.n_vertices])
    with pytest.raises(IndexError, match="out of range"):
        sp.select_vertices(m, [-1])
    with pytest.raises(ValueError, match="primitive must be one of vertex, edge, halfedge, face; got 'point'"):
        s.select(m, "toggle", "point", view=view, point=(10, 10))
    with pytest.raises(ValueError, match="0x240"):
        s.select(m, "volume_lasso", "vertex", view=MatrixView(s, view.view_matrix, view.projection_matrix, 0, 240),
                 polygon=STAR)
    with pytest.raises(ValueError, match="0x0"):
        MatrixView(s, view.view_matrix, view.projection_matrix, 0, 0).pick(1, 1)
    with pytest.raises(ValueError, match="mode"):
        s.select(m, "volume_lasso", "vertex", view=view, polygon=STAR, mode="add")
    with pytest.raises(ValueError, match="radius"):
        s.select(m, "sphere", "vertex", view=view, point=(160, 120))
    with pytest.raises(ValueError, match="metaphor"):
        s.select(m, "paint", "vertex", view=view, point=(160, 120))
    after = [getattr(m.selection, p) for p in ("vertices", "edges", "faces")]
    assert all(np.array_equal(a, b) for a, b in zip(before, after))
    assert len(s.script_log()) == nlog


def test_bvh_rebuilds_after_geometry_update():
    s, m = fresh("bunny.off")
    view = camera(s, m)
    hit = view.pick(W / 2, H / 2)
    assert hit is not None
    m.set_points(np.asarray(m.points) + np.array([1000.0, 0, 0]))
    assert view.pick(W / 2, H / 2) is None

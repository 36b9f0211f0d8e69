"""GPU id-buffer picking agrees with the CPU ray cast (BVH) on real meshes."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper.gpu_pick import pick_gpu_many

MESHES = ["bunny.off", "armadillo.obj", "elephant-with-holes.off", "bones.off", "spot_quadrangulated.obj"]
W, H = 240, 180
GRID = [(x + 0.5, y + 0.5) for y in range(0, H, 4) for x in range(0, W, 4)]


def _adjacent(mesh, f, g) -> bool:
    return bool(_face_set(mesh, f) & _face_set(mesh, g))


def _compare(scene, view):
    gpu = pick_gpu_many(view, GRID)
    hits = agree = 0
    for (x, y), g in zip(GRID, gpu):
        c = view.pick(x, y)
        assert (c is None) == (g is None) or _near_silhouette(view, x, y), f"hit/miss differ at {(x, y)}"
        if c is None or g is None:
            continue
        hits += 1
        assert g.object is c.object or _near_silhouette(view, x, y)
        if g.object is c.object and g.face == c.face:
            agree += 1
            assert g.vertex in _face_set(c.object, c.face) and g.edge >= 0
            diag = np.linalg.norm(np.ptp(np.asarray(c.object.points), axis=0))
            assert np.linalg.norm(np.subtract(g.point, c.point)) < 2e-3 * diag
        elif g.object is c.object:
            assert _adjacent(c.object, g.face, c.face), f"faces {g.face} and {c.face} at {(x, y)} are not neighbours"
    return hits, agree


def _face_set(mesh, f):
    if hasattr(mesh, "face_offsets"):
        off = np.asarray(mesh.face_offsets)
        return set(np.asarray(mesh.face_indices)[off[f]:off[f + 1]].tolist())
    return set(np.asarray(mesh.faces)[f].tolist())


def _near_silhouette(view, x, y):
    """A pixel whose neighbours disagree about hit/miss or object: rasterization and ray casting may differ there."""
    around = [view.pick(x + dx, y + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)]
    return len({None if a is None else id(a.object) for a in around}) > 1


@pytest.mark.parametrize("name", MESHES)
def test_gpu_pick_matches_cpu_pick(data_dir, name):
    scene = of.Scene()
    scene.load(str(data_dir / "meshes" / name))
    view = scene.view(W, H)
    view.view_all()
    view.camera.orbit(30, 15)
    hits, agree = _compare(scene, view)
    assert hits > 200, "the mesh must cover a good part of the view"
    assert agree >= 0.99 * hits, f"{agree} of {hits} picks agree"


def test_gpu_pick_tells_objects_apart(data_dir):
    scene = of.Scene()
    a = scene.load(str(data_dir / "meshes" / "bunny.off"))
    b = scene.load(str(data_dir / "meshes" / "bunny.off"))
    b.points[:, 0] += 0.12
    b.update(of.Update.GEOMETRY)
    view = scene.view(W, H)
    view.view_all()
    hits, agree = _compare(scene, view)
    seen = {id(g.object) for g in pick_gpu_many(view, GRID) if g is not None}
    assert seen == {id(a), id(b)}
    assert agree >= 0.99 * hits


def test_gpu_pick_restores_the_view_and_misses_background(data_dir):
    scene = of.Scene()
    scene.load(str(data_dir / "meshes" / "bunny.off"))
    view = scene.view(W, H)
    view.view_all()
    view.renderer, view.draw_mode, view.post_processors = "normals", "smooth+wireframe", ["sobel"]
    settings = (view.renderer, view.draw_mode, view.post_processors)
    before = view.snapshot()
    assert view.pick_gpu(0.5, 0.5) is None and view.pick(0.5, 0.5) is None
    assert (view.renderer, view.draw_mode, view.post_processors) == settings
    assert np.array_equal(view.snapshot(), before)


def test_gpu_pick_of_a_point_cloud_gives_the_drawn_point():
    """A point cloud's GPU cache has no triangle order: the drawn primitive is
    the point, the one a brute-force projection puts under the pixel."""
    scene = of.Scene()
    g = np.linspace(-0.8, 0.8, 5)
    P = np.array([(x, y, 0.0) for y in g for x in g])
    pc = scene.add(of.PointCloud.from_arrays(P))
    view = scene.view(W, H)
    view.camera.look_at((0, 0, 4), (0, 0, 0), (0, 1, 0))
    view.camera.orthographic()
    view.draw_mode = "points"
    M = np.asarray(view.projection_matrix) @ np.asarray(view.view_matrix)
    h = np.c_[P, np.ones(len(P))] @ M.T
    win = np.stack([(h[:, 0] / h[:, 3] + 1) * 0.5 * W, (1 - h[:, 1] / h[:, 3]) * 0.5 * H], axis=1)
    picks = pick_gpu_many(view, [tuple(w) for w in win])
    assert [p.vertex if p is not None and p.object is pc else None for p in picks] == list(range(len(P)))
    assert all(p.face == -1 and p.edge == -1 for p in picks)
    assert view.pick_gpu(0.5, 0.5) is None


def test_volume_meshes_are_picked_on_the_gpu_as_the_ray_cast_picks_them(scene):
    """The id buffers give the object (front-most of a volume mesh and a surface mesh); the volume mesh's own
    selector the face, cell, vertex and edge under the point, so both picks agree away from silhouettes."""
    g = np.arange(3) / 2
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    idx = lambda i, j, k: i + 3 * (j + 3 * k)  # noqa: E731
    cells = [[idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
              idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]
             for k in range(2) for j in range(2) for i in range(2)]
    vm = scene.add(of.HexahedralMesh.from_arrays(points, np.array(cells)))
    mesh = scene.add(of.TriangleMesh.from_arrays(np.array([[1.2, 0, 0], [2.2, 0, 0], [1.2, 1, 0.0]]), np.array([[0, 1, 2]])))
    view = scene.view(W, H)
    view.camera.look_at((2.5, 2.0, 3.0), (0.8, 0.5, 0.5))
    view.snapshot()
    compared = 0
    for (px, py), gpu in zip(GRID, pick_gpu_many(view, GRID)):
        cpu = view.pick(px, py)
        if cpu is None or gpu is None or _near_silhouette(view, px, py):
            continue
        assert gpu.object is cpu.object, (px, py)
        if cpu.object is vm:
            assert (gpu.face, gpu.elements["cell"], gpu.vertex, gpu.edge) == (cpu.face, cpu.elements["cell"], cpu.vertex, cpu.edge)
            compared += 1
    assert compared > 200 and mesh is not None

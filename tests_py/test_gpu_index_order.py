"""The drawn triangle order (vertex cache, then overdraw; cpp/render/index_order.h): the background
overdraw step ends in the image and the triangle -> face map of the synchronous path, and the map
stays right (GPU picks agree with the CPU ray cast after the swap)."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper import _core
from openflipper.gpu_pick import pick_gpu_many

W, H = 240, 180
GRID = [(x + 0.5, y + 0.5) for y in range(0, H, 4) for x in range(0, W, 4)]


@pytest.fixture
def background():
    """Turns the background step on for the test, and off again after it (the default)."""
    _core.gpu_background_optimize(True)
    yield
    _core.gpu_background_optimize(False)


def _view(scene):
    view = scene.view(W, H)
    view.view_all()
    view.camera.orbit(30, 15)
    return view


@pytest.mark.parametrize("name", ["bunny.off", "spot_quadrangulated.obj"])
def test_background_step_ends_in_the_synchronous_image(data_dir, name, background):
    scene = of.Scene()
    mesh = scene.load(str(data_dir / "meshes" / name))
    view = _view(scene)
    _core.gpu_background_optimize(False)
    sync_image = view.snapshot()
    sync_faces = _core.gpu_triangle_faces(mesh).copy()

    _core.gpu_background_optimize(True)
    mesh.update(of.Update.TOPOLOGY)  # uploads again, the overdraw step now on a worker thread
    first = view.snapshot()
    _core.gpu_finish(mesh)
    final = view.snapshot()
    assert np.array_equal(final, sync_image)
    assert np.array_equal(_core.gpu_triangle_faces(mesh), sync_faces)
    # The cache order draws the same surface: only depth ties may resolve differently.
    assert np.mean(np.any(first != sync_image, axis=2)) < 0.005


def test_drawn_triangles_cover_every_face(data_dir):
    """Each face's fan triangles are drawn once: a triangle mesh's map is a permutation of its faces,
    a polygon's face appears (corners - 2) times."""
    scene = of.Scene()
    tri = scene.load(str(data_dir / "meshes" / "bunny.off"))
    poly = scene.load(str(data_dir / "meshes" / "spot_quadrangulated.obj"))
    _view(scene).snapshot()
    assert np.array_equal(np.sort(_core.gpu_triangle_faces(tri)), np.arange(tri.n_faces))
    corners = np.diff(np.asarray(poly.face_offsets))
    assert np.array_equal(np.bincount(_core.gpu_triangle_faces(poly), minlength=len(corners)), corners - 2)


def test_gpu_picks_after_the_swap_agree_with_the_cpu_ray_cast(data_dir, background):
    scene = of.Scene()
    mesh = scene.load(str(data_dir / "meshes" / "armadillo.obj"))
    view = _view(scene)
    view.snapshot()
    _core.gpu_finish(mesh)
    view.snapshot()
    hits = agree = 0
    for (x, y), g in zip(GRID, pick_gpu_many(view, GRID)):
        c = view.pick(x, y)
        if c is None or g is None:
            continue
        hits += 1
        agree += g.face == c.face
    assert hits > 200
    assert agree >= 0.98 * hits, f"{agree} of {hits} picks agree"

"""One view model for headless work and the app: a View split into viewports, each of which picks,
selects and snapshots in its own window coordinates, and a View that hands a whole-image point to the
viewport under it. (The app's of.app.view is the same class over the window's viewports: test_app.py.)"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper.selection import MatrixView

W, H = 120, 90  # each viewport of a horizontal split of 240 x 90


@pytest.fixture
def split(data_dir):
    scene = of.Scene()
    mesh = scene.load(data_dir / "meshes" / "bunny.off")
    view = scene.view(2 * W, H, layout="horizontal")
    view.view_all()
    view.viewports[1].camera.orbit(70, 15)
    return scene, mesh, view


def test_viewports_are_stable_objects_of_the_current_layout(split):
    _, _, view = split
    left, right = view.viewports
    assert view.viewports[1] is right and right.index == 1 and right.view is view
    assert left.rect == (0, 0, W, H) and right.rect == (W, 0, W, H) and (right.width, right.height) == (W, H)
    view.layout = "single"
    assert len(view.viewports) == 1 and view.viewports[0] is left and left.width == 2 * W
    with pytest.raises(IndexError):
        right.renderer  # gone with the split


def test_a_viewport_picks_in_its_own_coordinates_as_its_camera_does(split):
    scene, _, view = split
    right = view.viewports[1]
    reference = MatrixView(scene, right.view_matrix, right.projection_matrix, W, H)
    hits = 0
    for x in np.linspace(5.5, W - 5.5, 23):
        for y in np.linspace(5.5, H - 5.5, 17):
            a, b, c = right.pick(x, y), view.pick(W + x, y), reference.pick(x, y)
            assert (a is None) == (b is None) == (c is None)
            if a is not None:
                hits += 1
                assert a.face == b.face == c.face and a.point == b.point == c.point
    assert hits > 40
    assert view.pick(2 * W + 3, 10) is None  # off the image


def test_a_viewport_snapshot_is_its_part_of_the_view_image(split):
    _, _, view = split
    left, right = view.viewports
    img = view.snapshot()
    np.testing.assert_array_equal(right.snapshot(), img[:, W:])
    color, depth = left.snapshot(depth=True)
    assert color.shape == (H, W, 4) and depth.shape == (H, W)
    np.testing.assert_array_equal(depth, view.snapshot_depth()[:, :W])
    assert not np.array_equal(img[:, :W], img[:, W:])  # two cameras


def test_select_in_a_split_view_goes_to_the_viewport_under_the_lasso(split):
    scene, mesh, view = split
    right = view.viewports[1]
    lasso = [(20, 15), (100, 20), (95, 75), (25, 70)]
    kernel = of._core._compute_selection(mesh, "volume_lasso", "face", right.view_matrix, right.projection_matrix,
                                         W, H, np.array(lasso, float))
    got = view.select(mesh, "volume_lasso", "face", polygon=[(W + x, y) for x, y in lasso])
    assert len(kernel) > 50 and np.array_equal(got, kernel)
    assert np.array_equal(np.flatnonzero(mesh.selection.faces), np.sort(kernel))
    again = right.select(mesh, "volume_lasso", "face", polygon=lasso, mode="deselect")
    assert np.array_equal(again, kernel) and not mesh.selection.faces.any()
    with pytest.raises(ValueError, match="split into 2 viewports"):
        scene.select(mesh, "volume_lasso", "face", view=view, polygon=lasso)
    one = scene.view(W, H)
    one.camera.look_at(right.camera.eye, right.camera.center, right.camera.up)
    one.camera.set_near_far(right.camera.near, right.camera.far)
    assert np.array_equal(scene.select(mesh, "volume_lasso", "face", view=one, polygon=lasso), kernel)


def test_gpu_pick_of_a_viewport_agrees_with_its_cpu_pick(split):
    """The id buffers of the viewport's part of the image: the same surface point as the ray cast, within a
    pixel's footprint (a face here is about a pixel wide, so the face itself may be the neighbour), but for
    a pixel on a silhouette now and then (test_gpu_pick.py: 99% on larger faces)."""
    _, mesh, view = split
    right = view.viewports[1]
    diag = np.linalg.norm(np.subtract(*mesh.bounding_box()))
    both = near = 0
    for x in np.linspace(10.5, W - 10.5, 12):
        for y in np.linspace(10.5, H - 10.5, 9):
            cpu, gpu, whole = right.pick(x, y), right.pick_gpu(x, y), view.pick_gpu(W + x, y)
            assert (gpu is None) == (whole is None) and (gpu is None or gpu.face == whole.face)
            if cpu is not None and gpu is not None:
                both += 1
                near += np.linalg.norm(np.subtract(cpu.point, gpu.point)) < 0.02 * diag
    assert both > 10 and near >= 0.9 * both

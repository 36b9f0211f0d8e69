"""Point clouds as splats (the "splats" renderer) and k-nearest-neighbour radii.

References: radii against a brute-force numpy kNN; coverage and depth of a
densely sampled plane against the plane's analytic depth per pixel (each
pixel's ray intersected with the plane in numpy through the camera's
matrices); the image area of one splat against its disc's analytic ellipse
(orthographic: a disc of radius r tilted by t covers pi r^2 cos t).
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W, H = 160, 120
NORMAL = np.array([-0.3, 0.2, 1.0]) / np.linalg.norm([-0.3, 0.2, 1.0])  # the plane z = 0.3 x - 0.2 y


def brute_force_radii(points: np.ndarray, k: int) -> np.ndarray:
    d = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=-1)
    return np.sort(d, axis=1)[:, min(k, len(points) - 1)]  # column 0: the point itself


def test_knn_radii_equal_brute_force():
    rng = np.random.default_rng(7)
    pts = rng.normal(size=(400, 3)) * (1.0, 0.5, 2.0)
    for k in (1, 4, 8, 16):
        np.testing.assert_allclose(of.estimate_point_radii(pts, k), brute_force_radii(pts, k), rtol=1e-6)
    cloud = of.PointCloud.from_arrays(pts)
    np.testing.assert_allclose(cloud.estimate_radii(k=6), brute_force_radii(pts, 6), rtol=1e-6)
    assert cloud.radii is None  # estimating leaves the cloud as it was
    np.testing.assert_allclose(of.estimate_point_radii(pts[:5], 10), brute_force_radii(pts[:5], 10), rtol=1e-6)  # k clamped to n - 1


def test_knn_radii_refuse_bad_input():
    with pytest.raises(ValueError, match="k must be >= 1"):
        of.estimate_point_radii(np.zeros((4, 3)), 0)
    with pytest.raises(ValueError, match="at least 2 points"):
        of.estimate_point_radii(np.zeros((1, 3)), 4)
    with pytest.raises(ValueError, match=r"shape \(n, 3\)"):
        of.estimate_point_radii(np.zeros((4, 2)), 4)


def plane_cloud(spacing: float, normals: bool, radii: float | None = None, seed: int = 3) -> of.PointCloud:
    """A jittered grid over [-1, 1]^2 lifted onto the plane, its normals the plane's."""
    g = np.arange(-1.0, 1.0 + 1e-9, spacing)
    x, y = (a.ravel() for a in np.meshgrid(g, g))
    rng = np.random.default_rng(seed)
    x = np.clip(x + rng.uniform(-0.2, 0.2, x.shape) * spacing, -1, 1)
    y = np.clip(y + rng.uniform(-0.2, 0.2, y.shape) * spacing, -1, 1)
    pts = np.stack([x, y, 0.3 * x - 0.2 * y], axis=1)
    return of.PointCloud.from_arrays(pts, normals=np.tile(NORMAL, (len(pts), 1)) if normals else None,
                                     radii=None if radii is None else np.full(len(pts), radii))


def plane_view(scene, renderer="splats"):
    v = scene.view(W, H)
    v.camera.look_at((0.8, -1.2, 2.6), (0, 0, 0), (0, 1, 0))
    v.renderer = renderer
    return v


def analytic_plane(cam):
    """Per pixel: window depth of the plane z = 0.3 x - 0.2 y under the pixel's center, and the hit's (x, y)."""
    inv = np.linalg.inv(np.asarray(cam.projection_matrix) @ np.asarray(cam.view_matrix))
    px, py = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
    ndc_x, ndc_y = px / W * 2 - 1, 1 - py / H * 2

    def world(z):
        p = np.stack([ndc_x, ndc_y, np.full_like(ndc_x, z), np.ones_like(ndc_x)], axis=-1) @ inv.T
        return p[..., :3] / p[..., 3:]

    a, b = world(-1.0), world(1.0)
    d = b - a
    t = -(a @ NORMAL) / (d @ NORMAL)  # the plane passes through the origin
    hit = a + t[..., None] * d
    clip = np.concatenate([hit, np.ones_like(t)[..., None]], axis=-1) @ (np.asarray(cam.projection_matrix) @ np.asarray(cam.view_matrix)).T
    return clip[..., 2] / clip[..., 3] * 0.5 + 0.5, hit


@pytest.mark.parametrize("file_radii", [False, True], ids=["knn_radii", "file_radii"])
def test_splats_cover_a_sampled_plane_at_its_depth(scene, file_radii):
    h = 0.04
    scene.add(plane_cloud(h, normals=True, radii=h * 1.2 if file_radii else None))
    v = plane_view(scene)
    img, depth = v.snapshot(depth=True)
    ref_depth, hit = analytic_plane(v.camera)
    inside = (np.abs(hit[..., 0]) < 1 - 2 * h) & (np.abs(hit[..., 1]) < 1 - 2 * h)
    assert inside.sum() > 0.3 * W * H, "the plane must fill much of the image"
    holes = inside & (depth >= 1.0)
    assert holes.sum() == 0, f"{holes.sum()} pixels inside the sampled square are not covered"
    assert np.all(np.abs(img[inside][:, :3].astype(int) - 255).max(axis=1) > 0), "covered pixels show the background"
    covered = depth < 1.0
    err = np.abs(depth[covered] - ref_depth[covered])
    assert err.max() < 2e-6, f"depth off the plane by up to {err.max():.2e} (window depth)"


def test_points_without_normals_are_round_world_sized_sprites(scene):
    r = 0.1
    scene.add(of.PointCloud.from_arrays(np.zeros((1, 3)), radii=np.array([r])))
    v = scene.view(W, H)
    v.camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0)).orthographic()
    v.camera.set_near_far(1.0, 5.0)
    v.renderer = "splats"
    _, depth = v.snapshot(depth=True)
    r_px = r * v.camera.projection_matrix[1][1] * H / 2  # orthographic: y_ndc = P11 * y
    area = (depth < 1).sum()
    assert abs(area - np.pi * r_px ** 2) < 0.05 * np.pi * r_px ** 2 + 2 * np.pi * r_px, (area, np.pi * r_px ** 2)
    ys, xs = np.nonzero(depth < 1)
    assert abs((xs.max() - xs.min()) - (ys.max() - ys.min())) <= 1, "a round sprite"


def test_an_oriented_splat_is_its_discs_ellipse(scene):
    r, tilt = 0.1, np.radians(60)
    n = np.array([[np.sin(tilt), 0.0, np.cos(tilt)]])
    scene.add(of.PointCloud.from_arrays(np.zeros((1, 3)), normals=n, radii=np.array([r])))
    v = scene.view(W, H)
    v.camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0)).orthographic()
    v.camera.set_near_far(1.0, 5.0)
    v.renderer = "splats"
    _, depth = v.snapshot(depth=True)
    r_px = r * v.camera.projection_matrix[1][1] * H / 2
    ys, xs = np.nonzero(depth < 1)
    expected = np.pi * r_px ** 2 * np.cos(tilt)
    assert abs((depth < 1).sum() - expected) < 0.05 * expected + 2 * np.pi * r_px, ((depth < 1).sum(), expected)
    width, height = xs.max() - xs.min() + 1, ys.max() - ys.min() + 1
    assert abs(width - 2 * r_px * np.cos(tilt)) <= 2 and abs(height - 2 * r_px) <= 2, (width, height, r_px)


@pytest.mark.parametrize("name", ["kitten.xyz", "bun000.ply"])
def test_point_cloud_files_render_as_splats(scene, data_dir, name):
    cloud = scene.load(data_dir / "pointclouds" / name)
    has_normals = cloud.normals is not None
    assert has_normals == (name == "kitten.xyz"), "one file with normals, one without"
    v = scene.view(W, H)
    v.view_all()
    points = v.snapshot(depth=True)[1] < 1  # shaded: round points of 4 pixels
    v.renderer = "splats"
    img, depth = v.snapshot(depth=True)
    splats = depth < 1
    assert splats.sum() > 0.1 * W * H
    # The splats cover the points' silhouette (their discs reach the neighbours) inside a rim of two pixels,
    # where the points' 4-pixel sprites reach further than discs seen edge on.
    inner = points.copy()
    for shift in (1, 2):
        for axis in (0, 1):
            inner &= np.roll(points, shift, axis) & np.roll(points, -shift, axis)
    assert inner.sum() > 0.05 * W * H
    assert (splats & inner).sum() >= 0.98 * inner.sum(), f"{(inner & ~splats).sum()} of {inner.sum()} inner pixels uncovered"
    assert v.stats()["passes"] == 2


def test_splat_options_are_checked(scene):
    scene.add(plane_cloud(0.2, normals=True))
    v = plane_view(scene)
    v.renderer_options = {"k": 0}
    with pytest.raises(ValueError, match="option k must be a whole number"):
        v.snapshot()
    v.renderer_options = {"radius_scale": 2.0, "k": 4}
    wide = (v.snapshot(depth=True)[1] < 1).sum()
    v.renderer_options = {"radius_scale": 0.5, "k": 4}
    narrow = (v.snapshot(depth=True)[1] < 1).sum()
    assert wide > narrow
    with pytest.raises(ValueError, match="has no option 'size'"):
        v.renderer_options = {"size": 1}

"""Stereo: per-eye off-axis projection against the formula, anaglyph,
side-by-side and top-bottom outputs against the eyes' own renders, zero
separation against mono."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W, H = 120, 90


def frustum(l, r, b, t, n, f):
    """glFrustum's matrix."""
    return np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                     [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                     [0, 0, -1, 0]])


@pytest.fixture
def view(scene, data_dir):
    scene.load(str(data_dir / "meshes" / "bunny.off"))
    v = scene.view(W, H)
    v.camera.look_at((0.1, 0.15, 0.35), (-0.02, 0.1, 0.0), (0, 1, 0))
    return v


def test_eye_projections_follow_the_off_axis_formula(view):
    cam = view.camera
    cam.eye_separation, cam.focal_distance = 0.02, 0.3
    n, f = cam.near, cam.far
    top = n * np.tan(np.radians(cam.fovy_deg) / 2)
    right = top * W / H
    shift = 0.5 * 0.02 * n / 0.3
    np.testing.assert_allclose(cam.stereo_projection_matrix("left"), frustum(-right + shift, right + shift, -top, top, n, f), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(cam.stereo_projection_matrix("right"), frustum(-right - shift, right - shift, -top, top, n, f), rtol=1e-12, atol=1e-12)
    mono = cam.view_matrix
    for eye, sign in (("left", -1), ("right", 1)):
        T = np.eye(4)
        T[0, 3] = -sign * 0.01  # the eye moves by half the separation along the camera's x
        np.testing.assert_allclose(cam.stereo_view_matrix(eye), T @ mono, atol=1e-12)
    # Both eyes see a point on the focal plane at the same pixel (zero parallax), nearer points apart.
    def pixel(eye, p):
        q = cam.stereo_projection_matrix(eye) @ cam.stereo_view_matrix(eye) @ np.append(p, 1.0)
        return q[:2] / q[3]
    eye_pos, center = np.array(cam.eye), np.array(cam.center)
    on_focal = eye_pos + 0.3 * (center - eye_pos) / np.linalg.norm(center - eye_pos)
    np.testing.assert_allclose(pixel("left", on_focal), pixel("right", on_focal), atol=1e-12)
    near_point = eye_pos + 0.15 * (center - eye_pos) / np.linalg.norm(center - eye_pos)
    assert pixel("left", near_point)[0] - pixel("right", near_point)[0] > 0.01  # crossed parallax in front of the focal plane


def test_defaults_and_errors(view):
    cam = view.camera
    d = np.linalg.norm(np.array(cam.eye) - np.array(cam.center))
    assert cam.focal_distance == pytest.approx(d)
    assert cam.eye_separation == pytest.approx(d / 30)
    with pytest.raises(ValueError, match="eye_separation"):
        cam.eye_separation = -1
    with pytest.raises(ValueError, match="valid: center, left, right"):
        cam.stereo_view_matrix("middle")
    with pytest.raises(ValueError, match="anaglyph_dubois"):
        view.stereo = "interlaced"


def test_anaglyph_takes_red_from_the_left_eye_and_green_blue_from_the_right(view):
    view.camera.eye_separation = 0.02
    left, right = view.snapshot(eye="left"), view.snapshot(eye="right")
    assert np.abs(left.astype(int) - right).max() > 50  # the eyes differ
    view.stereo = "anaglyph"
    img = view.snapshot()
    np.testing.assert_array_equal(img[..., 0], left[..., 0])
    np.testing.assert_array_equal(img[..., 1:3], right[..., 1:3])


def test_dubois_anaglyph_applies_its_matrices(view):
    view.camera.eye_separation = 0.02
    left = view.snapshot(eye="left")[..., :3] / 255.0
    right = view.snapshot(eye="right")[..., :3] / 255.0
    view.stereo = "anaglyph_dubois"
    img = view.snapshot()[..., :3].astype(np.float64)
    ML = np.array([[0.456100, 0.500484, 0.176381], [-0.0400822, -0.0378246, -0.0157589], [-0.0152161, -0.0205971, -0.00546856]])
    MR = np.array([[-0.0434706, -0.0879388, -0.00155529], [0.378476, 0.73364, -0.0184503], [-0.0721527, -0.112961, 1.2264]])
    expected = np.clip(left @ ML.T + right @ MR.T, 0, 1) * 255
    assert np.abs(img - expected).max() <= 1


@pytest.mark.parametrize("mode", ["side_by_side", "top_bottom"])
def test_split_outputs_hold_each_eye(view, scene, mode):
    view.camera.eye_separation = 0.02
    view.stereo = mode
    img = view.snapshot()
    half = scene.view(W // 2, H) if mode == "side_by_side" else scene.view(W, H // 2)
    half.camera.look_at(view.camera.eye, view.camera.center, view.camera.up)
    half.camera.set_near_far(view.camera.near, view.camera.far)
    half.camera.eye_separation = 0.02
    parts = (img[:, :W // 2], img[:, W // 2:]) if mode == "side_by_side" else (img[:H // 2], img[H // 2:])
    np.testing.assert_array_equal(parts[0], half.snapshot(eye="left"))
    np.testing.assert_array_equal(parts[1], half.snapshot(eye="right"))


def test_zero_separation_is_mono(view):
    mono, mono_depth = view.snapshot(depth=True)
    view.camera.eye_separation = 0.0
    view.stereo = "anaglyph"
    img, depth = view.snapshot(depth=True)
    np.testing.assert_array_equal(img, mono)
    np.testing.assert_array_equal(depth, mono_depth)
    np.testing.assert_array_equal(view.snapshot(eye="left"), mono)


def test_eye_snapshot_returns_color_and_depth(view):
    view.camera.eye_separation = 0.02
    img, depth = view.snapshot(depth=True, eye="left")
    assert img.shape == (H, W, 4) and depth.shape == (H, W)
    assert ((depth < 1) == np.any(img[..., :3] != 255, axis=-1)).mean() > 0.99


def test_color_plus_depth_output(view):
    plain, depth = view.snapshot(depth=True)
    view.post_processors = ["color_depth"]
    img = view.snapshot()
    half = W // 2
    np.testing.assert_array_equal(img[:, :half], plain[:, 0:2 * half:2])
    n, f = view.camera.near, view.camera.far
    d = depth[:, 0:2 * half:2].astype(np.float64)
    z = 2 * n * f / (f + n - (2 * d - 1) * (f - n))                     # eye depth
    gray = np.where(d >= 1, 0, np.clip((f - z) / (f - n), 0, 1)) * 255  # white near, black far and background
    assert np.abs(img[:, half:2 * half, 0] - gray).max() <= 1
    assert np.all(img[:, half:2 * half, 0] == img[:, half:2 * half, 2])


def test_pointer_sits_at_the_depth_under_its_pixel_along_the_surface_normal(scene):
    # A plane through the origin with a known normal, seen at an angle.
    n = np.array([0.3, 0.4, 0.866])
    n /= np.linalg.norm(n)
    t = np.cross(n, (1, 0, 0))
    t /= np.linalg.norm(t)
    b = np.cross(n, t)
    P = np.array([0.8 * (s * t + r * b) for s, r in ((-1, -1), (1, -1), (1, 1), (-1, 1))])
    scene.add(of.TriangleMesh.from_arrays(P, np.array([(0, 1, 2), (0, 2, 3)], dtype=np.int64)))
    v = scene.view(W, H)
    v.camera.look_at((0.5, 0.3, 3), (0, 0, 0), (0, 1, 0))
    depth = v.snapshot_depth()
    position, normal = v.pointer_at(70, 40, size=0.1)
    assert v.has_pointer
    x, y, z = v.camera.project(position)
    assert (int(x), int(y)) == (70, 40)
    assert z == pytest.approx(float(depth[40, 70]), abs=1e-6)  # the pointer's depth is the depth buffer's at its pixel
    assert abs(np.dot(position, n)) < 1e-3                     # on the plane
    assert np.degrees(np.arccos(min(1.0, abs(np.dot(normal, n))))) < 3  # along its normal
    img = v.snapshot()
    orange = (img[..., 0] > 200) & (img[..., 1] > 90) & (img[..., 1] < 170) & (img[..., 2] < 60)
    assert orange.sum() > 20  # drawn
    tip = v.camera.project(position + 0.1 * normal)  # half way along the drawn normal
    assert orange[int(tip[1]) - 1:int(tip[1]) + 2, int(tip[0]) - 1:int(tip[0]) + 2].any()
    assert v.pointer_at(1, 1) is None and not v.has_pointer     # background: no pointer

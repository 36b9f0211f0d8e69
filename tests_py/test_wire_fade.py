"""Mesh wireframes fade with density.

Each wireframe line's opacity is scaled by the mesh's median edge length,
projected to pixels at the line's depth, over 8 line widths (capped at 1),
so a dense mesh's lines darken its surface by a bounded amount instead of
making a solid silhouette. References: an orthographic top view with a
known pixel scale (from the projection matrix), where the edges' screen
length, hence the lines' alpha, is computed here and the blend of a red
line over the white background follows from it; and the mean darkening of
a dense grid's surface by its lines against that bound.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W = H = 128
SPACING = 8.0  # line widths: the screen length at and above which a line is opaque


def top_view(scene, draw_mode="wireframe"):
    v = scene.view(W, H)
    v.camera.look_at((0, 0, 4), (0, 0, 0), (0, 1, 0)).orthographic()
    v.camera.set_near_far(1.0, 8.0)
    v.draw_mode = draw_mode
    return v


def px_per_unit(v):
    return v.camera.projection_matrix[1][1] * H / 2


def grid(scene, n, half=0.8):
    """n x n squares over [-half, half]^2, each split by a diagonal."""
    t = np.linspace(-half, half, n + 1)
    x, y = np.meshgrid(t, t)
    P = np.c_[x.ravel(), y.ravel(), np.zeros(x.size)]
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a = (i * (n + 1) + j).ravel()
    F = np.r_[np.c_[a, a + 1, a + n + 2], np.c_[a, a + n + 2, a + n + 1]]
    return scene.add(of.TriangleMesh.from_arrays(P, F.astype(np.int64)))


def line_pixels(img, rgb=(255, 0, 0), tol=6):
    return np.all(np.abs(img[..., :3].astype(int) - np.array(rgb)) <= tol, axis=-1)


def test_edges_long_on_screen_are_opaque(scene):
    mesh = grid(scene, 3)  # squares of 0.53 units: far more than 8 pixels
    mesh.line_color = (1, 0, 0)
    v = top_view(scene)
    s = px_per_unit(v)
    assert 1.6 / 3 * s > 2 * SPACING
    img = v.snapshot()
    drawn = np.any(img[..., :3] < 250, axis=-1)
    # Every drawn pixel is the opaque line color: 4 lines of each direction and 3 diagonals.
    assert np.array_equal(line_pixels(img), drawn)
    assert drawn.sum() > 0.9 * (8 * 1.6 * s + 3 * 1.6 * s)


def test_short_edges_blend_by_their_screen_length(scene):
    v = top_view(scene)
    s = px_per_unit(v)
    n, side = 16, 4.0  # squares of 4 pixels: their sides, the median edge, get alpha 4 / 8
    half = n * side / s / 2
    mesh = grid(scene, n, half)
    mesh.line_color = (1, 0, 0)
    img = v.snapshot()[..., :3].astype(float)
    alpha = side / SPACING
    blend = np.array([255, (1 - alpha) * 255, (1 - alpha) * 255])  # red at alpha over white
    # The pixel halfway along each horizontal side lies on no other line.
    x0, y0 = W / 2 - n * side / 2, H / 2 - n * side / 2
    cols = (x0 + side * np.arange(n) + side / 2).astype(int)
    rows = (y0 + side * np.arange(1, n)).astype(int)
    samples = img[np.ix_(rows, cols)].reshape(-1, 3)
    close = np.all(np.abs(samples - blend) <= 8, axis=-1)
    assert close.mean() > 0.9, (close.mean(), samples[:4])
    assert not line_pixels(img.astype(np.uint8)).any()  # nothing is drawn opaque


def darkening(v, faces_only):
    """Mean darkening of the surface by its lines: 1 - luminance / the faces' own luminance."""
    img = v.snapshot()[..., :3].astype(float).mean(-1)
    inside = faces_only < 250
    return 1 - img[inside].mean() / faces_only[inside].mean()


def test_a_dense_mesh_stays_legible(scene):
    mesh = grid(scene, 96)  # squares of about 0.65 pixels: every pixel crossed by lines
    mesh.base_color = (0.9, 0.9, 0.9)
    v = top_view(scene, "flat")
    assert 1.6 / 96 * px_per_unit(v) < 1
    faces_only = v.snapshot()[..., :3].astype(float).mean(-1)
    v.draw_mode = "flat+wireframe"
    faded = darkening(v, faces_only)
    # Unfaded, lines this dense would cover the surface (darkening near 1); faded, each pixel's few lines
    # each add alpha about 0.65 / 8 of the line color.
    assert 0.1 < faded < 0.6, faded
    # Zoomed in 8x the edges are about 5 pixels long: alpha about 5 / 8, over an eighth of the surface.
    v.camera.zoom(8)
    zoomed = v.snapshot()[..., :3]
    assert ((zoomed.astype(int).mean(-1) < 0.7 * faces_only.max()).mean() > 0.1)

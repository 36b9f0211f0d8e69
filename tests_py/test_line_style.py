"""Wireframe line color, width and opacity, per object (obj.line_color, obj.line_width).

References: an orthographic view of a unit square seen from above, whose five
edges (four sides and a diagonal) have known lengths in pixels: the pixels a
line colors are its length times its width; a translucent line over the
white background is the alpha blend of the two colors, computed here.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W = H = 120


def square(scene):
    mesh = of.TriangleMesh.from_arrays(np.array([(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)], dtype=float),
                                       np.array([(0, 1, 2), (0, 2, 3)], dtype=np.int64))
    return scene.add(mesh)


def top_view(scene, draw_mode="wireframe"):
    v = scene.view(W, H)
    v.camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0)).orthographic()
    v.camera.set_near_far(1.0, 5.0)
    v.draw_mode = draw_mode
    return v


def red_pixels(img, tol=60):
    c = img[..., :3].astype(int)
    return (c[..., 0] > 255 - tol) & (c[..., 1] < tol) & (c[..., 2] < tol)


def test_line_width_scales_the_pixels_a_line_covers(scene):
    obj = square(scene)
    obj.line_color = (1, 0, 0)
    v = top_view(scene)
    px_per_unit = v.camera.projection_matrix[1][1] * H / 2
    length = (4 + np.sqrt(2)) * px_per_unit  # the five edges, in pixels
    counts = {}
    for width in (1, 5):
        obj.line_width = width
        counts[width] = red_pixels(v.snapshot()).sum()
        assert abs(counts[width] - length * width) < 0.15 * length * width, (width, counts[width], length * width)
    assert obj.line_width == 5 and obj.line_color == (1.0, 0.0, 0.0, 1.0)


def test_a_translucent_line_blends_over_what_is_behind(scene):
    obj = square(scene)
    v = top_view(scene)
    obj.line_color = (1, 0, 0, 0.5)
    obj.line_width = 3
    img = v.snapshot()[..., :3].astype(float)
    expected = 0.5 * np.array([255, 0, 0]) + 0.5 * np.array([255, 255, 255])  # over the white background
    on_line = np.all(np.abs(img - expected) <= 2, axis=-1)
    assert on_line.sum() > 0.5 * (4 + np.sqrt(2)) * v.camera.projection_matrix[1][1] * H / 2 * 3
    # Every line pixel is the background seen through k of the lines (k > 1 where they cross): 255 * (1, 0.5^k, 0.5^k).
    drawn = np.any(img < 254, axis=-1)
    blends = [np.all(np.abs(img - 255 * np.array([1, 0.5 ** k, 0.5 ** k])) <= 2, axis=-1) for k in (1, 2, 3)]
    assert np.all(np.logical_or.reduce(blends)[drawn]), "a line pixel is not a blend of the line over the background"


def test_line_color_shows_over_faces_and_is_recorded(scene):
    obj = square(scene)
    obj.base_color = (0.2, 0.4, 0.9)
    v = top_view(scene, "flat+wireframe")
    default_lines = red_pixels(v.snapshot()).sum()
    obj.line_color = (1, 0, 0, 1)
    obj.line_width = 2
    assert default_lines == 0 and red_pixels(v.snapshot()).sum() > 100
    copy = of.Scene()
    copy.replay(scene.script_log())
    twin = copy.object(copy.ids()[0])
    assert twin.line_color == (1.0, 0.0, 0.0, 1.0) and twin.line_width == 2.0
    obj.line_color = None
    assert obj.line_color is None and red_pixels(v.snapshot()).sum() == 0


def test_line_style_refuses_bad_values(scene):
    obj = square(scene)
    with pytest.raises(ValueError, match="line_width must lie in"):
        obj.line_width = 0
    with pytest.raises(ValueError, match="line_color components must lie in 0..1"):
        obj.line_color = (2, 0, 0)
    with pytest.raises(ValueError, match=r"line_color must be \(r, g, b\)"):
        obj.line_color = (1, 0)
    assert obj.line_width == 1 and obj.line_color is None

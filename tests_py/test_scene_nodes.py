"""Per-object state, bounding-box and coordinate-system nodes (obj.point_size, depth_test,
backface_culling, show_bounding_box, show_coordsys); a group's state applies to its subtree.

References: an orthographic top view whose pixel scale is known from the
projection matrix, so a box's outline, an axis and a round point of a given
size have analytic pixel positions and areas; depth order and culling are
decided by which of two colored objects covers the pixels.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W = H = 128


def top_view(scene, draw_mode="smooth"):
    v = scene.view(W, H)
    v.camera.look_at((0, 0, 4), (0, 0, 0), (0, 1, 0)).orthographic()
    v.camera.set_near_far(1.0, 8.0)
    v.draw_mode = draw_mode
    return v


def to_pixels(v, xy):
    """Window pixel (column, row) of world points (x, y, 0) in the top view."""
    s = v.camera.projection_matrix[1][1] * H / 2  # pixels per world unit
    xy = np.atleast_2d(xy)
    return np.c_[W / 2 + xy[:, 0] * s, H / 2 - xy[:, 1] * s], s


def triangle(scene, corners, color, parent=None, z=0.0):
    P = np.c_[np.asarray(corners, dtype=float), np.full(3, z)]
    m = scene.add(of.TriangleMesh.from_arrays(P, np.array([(0, 1, 2)], dtype=np.int64)), parent=parent)
    m.base_color = color
    return m


def colored(img, rgb, tol=40):
    c = img[..., :3].astype(int)
    return np.all(np.abs(c - np.array(rgb)) <= tol, axis=-1)


def outline_mask(lo, hi, pad=1.6):
    """Pixels within pad of the outline of the window rectangle [lo, hi] (column, row)."""
    cols, rows = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
    inside_outer = (cols > lo[0] - pad) & (cols < hi[0] + pad) & (rows > lo[1] - pad) & (rows < hi[1] + pad)
    inside_inner = (cols > lo[0] + pad) & (cols < hi[0] - pad) & (rows > lo[1] + pad) & (rows < hi[1] - pad)
    return inside_outer & ~inside_inner


def test_bounding_box_node_outlines_the_object_box(scene):
    corners = [(-0.6, -0.3), (0.5, -0.5), (0.1, 0.6)]
    tri = triangle(scene, corners, (0.2, 0.4, 0.9))
    v = top_view(scene)
    assert not colored(v.snapshot(), (255, 255, 0)).any()
    tri.show_bounding_box = True
    yellow = colored(v.snapshot(), (255, 255, 0))
    p, _ = to_pixels(v, [np.min(corners, 0), np.max(corners, 0)])
    lo, hi = (p[0, 0], p[1, 1]), (p[1, 0], p[0, 1])  # window rows grow downwards: the box's top row is its max y
    expected = outline_mask(lo, hi)
    perimeter = 2 * ((hi[0] - lo[0]) + (hi[1] - lo[1]))
    assert yellow.sum() > 0.8 * perimeter
    assert (yellow & expected).sum() >= 0.97 * yellow.sum()


def test_a_groups_bounding_box_encloses_its_subtree_in_its_coordinates(scene):
    g = scene.add_group("pair")
    a = [(-0.7, -0.6), (-0.2, -0.6), (-0.45, -0.1)]
    b = [(0.1, 0.2), (0.6, 0.3), (0.3, 0.7)]
    triangle(scene, a, (1, 0, 0), parent=g)
    moved = triangle(scene, b, (0, 0, 1), parent=g)
    moved.transform = np.array([[1, 0, 0, 0.05], [0, 1, 0, -0.1], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)
    g.transform = np.array([[1, 0, 0, 0.1], [0, 1, 0, 0.05], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)
    g.show_bounding_box = True
    v = top_view(scene)
    yellow = colored(v.snapshot(), (255, 255, 0))
    pts = np.r_[np.array(a), np.array(b) + (0.05, -0.1)] + (0.1, 0.05)  # both children, moved as the group draws them
    p, _ = to_pixels(v, [pts.min(0), pts.max(0)])
    lo, hi = (p[0, 0], p[1, 1]), (p[1, 0], p[0, 1])
    perimeter = 2 * ((hi[0] - lo[0]) + (hi[1] - lo[1]))
    assert yellow.sum() > 0.8 * perimeter
    assert (yellow & outline_mask(lo, hi)).sum() >= 0.97 * yellow.sum()


def test_coordsys_node_draws_the_axes_at_the_object_origin(scene):
    corners = [(-0.4, -0.4), (0.4, -0.4), (0.0, 0.4)]  # largest side 0.8: axes 0.4 long
    tri = triangle(scene, corners, (0.8, 0.8, 0.8), z=-0.1)  # under the axes, which lie in z = 0
    tri.transform = np.array([[1, 0, 0, -0.3], [0, 1, 0, -0.2], [0, 0, 1, 0.5], [0, 0, 0, 1]], dtype=float)
    tri.show_coordsys = True
    v = top_view(scene)
    img = v.snapshot()
    red, green = colored(img, (255, 0, 0), 60), colored(img, (0, 255, 0), 60)
    (origin, x_end, y_end), s = to_pixels(v, [(-0.3, -0.2), (0.1, -0.2), (-0.3, 0.2)])
    rows, cols = np.nonzero(red)
    assert len(cols) > 0.8 * 0.4 * s
    assert np.all(np.abs(rows + 0.5 - origin[1]) <= 1.5)
    assert abs(cols.min() + 0.5 - origin[0]) <= 2 and abs(cols.max() + 0.5 - x_end[0]) <= 2
    rows, cols = np.nonzero(green)
    assert len(rows) > 0.8 * 0.4 * s
    assert np.all(np.abs(cols + 0.5 - origin[0]) <= 1.5)
    assert abs(rows.max() + 0.5 - origin[1]) <= 2 and abs(rows.min() + 0.5 - y_end[1]) <= 2


def point_areas(v, img, xy):
    """Dark pixels on white within 14 px of each point's window position (the points lie over 30 px apart)."""
    dark = img[..., :3].astype(int).sum(-1) < 600
    cols, rows = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
    centers, _ = to_pixels(v, xy)
    return np.array([(dark & (np.hypot(cols - c, rows - r) < 14)).sum() for c, r in centers])


def cloud(scene, xy, parent=None):
    P = np.c_[np.asarray(xy, dtype=float), np.zeros(len(xy))]
    pc = scene.add(of.PointCloud.from_arrays(P), parent=parent)
    pc.base_color = (0, 0, 0)
    return pc


def test_point_size_state_applies_to_the_subtree_and_children_override_it(scene):
    g = scene.add_group("points")
    upper, lower = [(-0.9, 0.6), (0.0, 0.6), (0.9, 0.6)], [(-0.9, -0.6), (0.0, -0.6), (0.9, -0.6)]
    inherits = cloud(scene, upper, parent=g)
    own = cloud(scene, lower, parent=g)
    v = top_view(scene, "points")
    default = point_areas(v, v.snapshot(), upper)
    assert np.all((default > 4) & (default < np.pi * 4 ** 2)), default  # a few pixels across by default
    g.point_size = 16
    own.point_size = 8
    img = v.snapshot()
    assert np.allclose(point_areas(v, img, upper), np.pi * 8 ** 2, rtol=0.15)  # the group's 16 px
    assert np.allclose(point_areas(v, img, lower), np.pi * 4 ** 2, rtol=0.2)   # its own 8 px
    assert inherits.point_size is None and g.point_size == 16.0
    g.point_size = None
    assert np.array_equal(point_areas(v, v.snapshot(), upper), default)


def test_depth_test_off_draws_a_subtree_over_what_lies_in_front(scene):
    triangle(scene, [(-0.8, -0.8), (0.8, -0.8), (0.0, 0.8)], (1, 0, 0), z=0.5)  # in front
    g = scene.add_group("behind")
    triangle(scene, [(-0.3, -0.3), (0.3, -0.3), (0.0, 0.3)], (0, 0, 1), parent=g, z=-0.5)
    v = top_view(scene, "flat")
    assert not colored(v.snapshot(), (0, 0, 255), 90).any()
    g.depth_test = False
    blue = colored(v.snapshot(), (0, 0, 255), 90)
    area = 0.5 * 0.6 * 0.6 * (v.camera.projection_matrix[1][1] * H / 2) ** 2
    assert abs(blue.sum() - area) < 0.1 * area


def test_backface_culling_hides_faces_turned_away(scene):
    g = scene.add_group("culled")
    away = triangle(scene, [(0.0, 0.8), (0.8, -0.8), (-0.8, -0.8)], (0, 0, 1), parent=g)  # clockwise: its back faces the eye
    v = top_view(scene, "flat")
    shown = colored(v.snapshot(), (0, 0, 255), 120).sum()
    assert shown > 1000
    g.backface_culling = True
    assert not colored(v.snapshot(), (0, 0, 255), 120).any()
    away.backface_culling = False  # the object's own state wins over its group's
    assert colored(v.snapshot(), (0, 0, 255), 120).sum() == shown


def test_node_properties_replay_and_bad_values_are_refused(scene):
    g = scene.add_group("g")
    tri = triangle(scene, [(0, 0), (1, 0), (0, 1)], (1, 1, 1), parent=g)
    g.point_size, g.depth_test, tri.backface_culling = 6, False, True
    tri.show_bounding_box, tri.show_coordsys = True, True
    copy = of.Scene()
    copy.replay(scene.script_log())
    g2, t2 = copy.find("g"), copy.find(tri.name)
    assert (g2.point_size, g2.depth_test, t2.backface_culling, t2.show_bounding_box, t2.show_coordsys) == (6.0, False, True, True, True)
    assert t2.point_size is None and t2.depth_test is None and g2.backface_culling is None
    with pytest.raises(ValueError, match="point_size"):
        tri.point_size = 0
    with pytest.raises((ValueError, TypeError), match="depth_test"):
        tri.depth_test = "no"
    assert tri.point_size is None and tri.depth_test is None

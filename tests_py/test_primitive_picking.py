"""Primitive objects are pickable (issue 19): view.pick finds a Plane, Sphere, Light, Camera or Coordsys where it
is drawn. References: ray-sphere and ray-plane intersections and the projection of the drawn lines, computed here
in numpy from the same matrices. No GL: the picks go through a MatrixView."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper.selection import MatrixView
from test_selection import look_at, perspective

W, H = 200, 150


def a_view(scene, eye=(0.4, 0.7, 4.0), target=(0.0, 0.0, 0.0)):
    return MatrixView(scene, look_at(eye, target), perspective(45, W / H, 0.1, 50), W, H)


def ray_of(view, x, y):
    """Origin and unit direction of the ray through window point (x, y)."""
    inv = np.linalg.inv(view.projection_matrix @ view.view_matrix)
    ndc = np.array([2 * x / W - 1, 1 - 2 * y / H])
    near, far = (inv @ np.r_[ndc, z, 1.0] for z in (-1.0, 1.0))
    near, far = near[:3] / near[3], far[:3] / far[3]
    d = far - near
    return near, d / np.linalg.norm(d)


def project(view, p):
    h = view.projection_matrix @ view.view_matrix @ np.r_[p, 1.0]
    return np.array([(h[0] / h[3] + 1) * 0.5 * W, (1 - h[1] / h[3]) * 0.5 * H])


def test_a_sphere_is_picked_where_the_ray_meets_it():
    s = of.Scene()
    c, r = np.array([0.3, -0.2, 0.1]), 0.6
    sphere = s.add(of.Sphere(center=tuple(c), radius=r))
    view = a_view(s)
    hits = misses = 0
    for x in np.linspace(5.5, W - 5.5, 23):
        for y in np.linspace(5.5, H - 5.5, 17):
            o, d = ray_of(view, x, y)
            b = d @ (o - c)
            dist = np.linalg.norm((o - c) - b * d)  # of the centre from the ray
            hit = view.pick(x, y)
            if dist > 1.25 * r:  # clear of the outline by more than the pick radius (4 px, 0.09 here)
                assert hit is None, (x, y)
                misses += 1
            elif dist < 0.95 * r:
                t = -b - np.sqrt(r * r - dist * dist)
                assert hit is not None and hit.object.id == sphere.id, (x, y)
                assert np.linalg.norm(np.array(hit.point) - (o + t * d)) < 0.02 * r, (x, y)  # 48 x 24 facets
                hits += 1
    assert hits > 20 and misses > 20


def test_a_plane_is_picked_on_it_inside_its_rectangle_only():
    s = of.Scene()
    plane = s.add(of.Plane(point=(0, 0, 0), normal=(0, 0, 1), width=2.0, height=1.0))
    view = a_view(s, eye=(0.3, -0.5, 3.0))
    inside = outside = 0
    for x in np.linspace(5.5, W - 5.5, 20):
        for y in np.linspace(5.5, H - 5.5, 15):
            o, d = ray_of(view, x, y)
            q = o - o[2] / d[2] * d  # on z = 0
            hit = view.pick(x, y)
            if abs(q[0]) < 0.95 and abs(q[1]) < 0.45:
                assert hit is not None and hit.object.id == plane.id
                np.testing.assert_allclose(hit.point, q, atol=1e-9)
                inside += 1
            elif abs(q[0]) > 1.1 or abs(q[1]) > 0.6:
                assert hit is None
                outside += 1
    assert inside > 20 and outside > 20


@pytest.mark.parametrize("make,a,b", [
    (lambda: of.Coordsys(size=0.5), (0, 0, 0), (0.5, 0, 0)),  # its x axis: pick near the middle
    (lambda: of.Light(kind="point", position=(0.2, 0.1, 0)), (0.2, 0.1, 0), (0.2, 0.1, 0)),  # the star's centre
    (lambda: of.Camera(position=(0.5, 0, 1), target=(0, 0, 0)), (0.5, 0, 1), (0.5, 0, 1)),  # the frustum's apex
], ids=["coordsys", "light", "camera"])
def test_line_primitives_are_picked_near_their_lines_only(make, a, b):
    s = of.Scene()
    obj = s.add(make())
    view = a_view(s)
    pa, pb = project(view, np.asarray(a, float)), project(view, np.asarray(b, float))
    on = (pa + pb) / 2 + np.array([0.0, 1.5])  # 1.5 px off the drawn line(s)
    hit = view.pick(*on)
    assert hit is not None and hit.object.id == obj.id
    assert view.pick(*(on + np.array([0.0, 40.0]))) is None
    assert view.pick(*(on + np.array([40.0, 0.0]))) is None


def test_the_front_most_primitive_wins_and_transforms_move_the_pick():
    s = of.Scene()
    plane = s.add(of.Plane(point=(0, 0, 0), normal=(0, 0, 1), width=4.0, height=4.0))
    sphere = s.add(of.Sphere(center=(0, 0, 0), radius=0.3))
    view = a_view(s, eye=(0, 0, 4))
    assert view.pick(W / 2, H / 2).object.id == sphere.id  # the sphere lies in front of the plane's centre
    m = np.eye(4)
    m[:3, 3] = (1.0, 0.0, 0.5)
    sphere.transform = m
    assert view.pick(W / 2, H / 2).object.id == plane.id
    moved = project(view, np.array([1.0, 0.0, 0.8]))  # the moved sphere's front
    hit = view.pick(*moved)
    assert hit.object.id == sphere.id and abs(hit.point[2] - 0.8) < 0.01


def test_primitives_have_no_elements_to_select():
    s = of.Scene()
    sphere = s.add(of.Sphere(radius=0.5))
    view = a_view(s)
    with pytest.raises(ValueError, match="Sphere"):
        s.select(sphere, "toggle", "vertex", view=view, point=(W / 2, H / 2))

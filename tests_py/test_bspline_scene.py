"""B-splines and primitives in a scene: registered types, logged and
replayable operations, undo/redo, info."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of


def curve():
    P = [[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 1, 0], [4, 0, 2]]
    return of.BSplineCurve(degree=3, control_points=P)


def test_types_are_registered_through_the_type_registry(scene):
    of.plugins.ensure_loaded()
    names = of._core.type_names()
    for t in ("BSplineCurve", "BSplineSurface", "Plane", "Sphere", "Light", "Camera", "Coordsys"):
        assert t in names and of._core._has_codec(t)


def test_operations_are_logged_and_replay_bit_for_bit(scene):
    c = scene.add(curve())
    c.name = "c"
    scene.plugins.bspline.insert_knot(c, u=0.3, times=2)
    scene.plugins.bspline.elevate_degree(c)
    scene.plugins.bspline.move_control_point(c, index=2, position=[0.5, 0.5, 0.5], relative=True, weight=2.0)
    c.control_points[0] = [-1, -1, -1]
    c.update(of.Update.GEOMETRY)
    log = scene.script_log()
    assert any("scene.plugins.bspline.insert_knot(obj=scene.object(1), u=0.3, times=2" in line for line in log), log
    other = of.Scene()
    other.replay(log)
    again = other.object(1)
    for name in ("knots", "control_points", "weights"):
        assert np.asarray(getattr(again, name)).tobytes() == np.asarray(getattr(c, name)).tobytes(), name
    assert again.name == "c" and again.degree == 4


def test_undo_and_redo(scene):
    c = scene.add(curve())
    knots, points = np.array(c.knots), np.array(c.control_points)
    view = c.control_points
    scene.plugins.bspline.move_control_point(c, index=1, position=[9, 9, 9])
    assert view[1].tolist() == [9, 9, 9]  # a move keeps the arrays: views see it
    scene.plugins.bspline.refine(c, segments=3)
    assert c.n_control_points == 5 + 2 * 2
    scene.undo(c)
    scene.undo(c)
    np.testing.assert_array_equal(c.knots, knots)
    np.testing.assert_array_equal(c.control_points, points)
    scene.redo(c)
    assert c.control_points[1].tolist() == [9, 9, 9]


def test_surface_to_mesh_and_info(scene):
    P = np.zeros((4, 4, 3))
    P[..., 0], P[..., 1] = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 4), indexing="ij")
    P[1:3, 1:3, 2] = 0.5
    s = scene.add(of.BSplineSurface(degree=3, control_points=P))
    info = s.info()
    assert info["degree_u"] == 3 and info["control_points"] == 16 and info["spans_u"] == 1 and info["clamped_v"] is True
    mesh = scene.plugins.bspline.to_mesh(s, tolerance=1e-4)
    assert isinstance(mesh, of.TriangleMesh)
    _, near = s.closest_point(np.asarray(mesh.points))
    assert np.linalg.norm(near - mesh.points, axis=1).max() < 1e-9  # vertices lie on the surface
    u, v = s.sample_parameters(1e-4)
    grid = s.evaluate_grid(u, v).reshape(-1, 3)
    assert mesh.n_vertices == len(grid)
    centers = np.asarray(mesh.points)[np.asarray(mesh.face_indices).reshape(-1, 3)].mean(axis=1)
    _, foot = s.closest_point(centers)
    assert np.linalg.norm(foot - centers, axis=1).max() <= 1e-4  # the tolerance holds at the triangles' centers
    assert any("scene.plugins.bspline.to_mesh(obj=scene.object(1), tolerance=1e-04" in line for line in scene.script_log())


def test_selection_assignments_are_logged(scene):
    c = scene.add(curve())
    c.selection.control_points = [True, False, True, False, False]
    c.selection.parameters = [0.25]
    log = scene.script_log()
    assert "scene.object(1).selection.control_points = of._mask(5, [0, 2])" in log
    assert "scene.object(1).selection.parameters = [0.25]" in log
    other = of.Scene()
    other.replay(log)
    np.testing.assert_array_equal(other.object(1).selection.control_points, [1, 0, 1, 0, 0])
    np.testing.assert_array_equal(other.object(1).selection.parameters, [0.25])


def test_primitives(scene):
    light = scene.add(of.Light(kind="directional", direction=(0, -1, -1)))
    assert light.kind == "directional" and light.direction == (0.0, -1.0, -1.0)
    light.kind = "spot"
    light.spot_angle = 20
    cam = scene.add(of.Camera(position=(0, 0, 5), target=(0, 0, 0), fovy=90, aspect=2, near_plane=1, far_plane=10))
    corners = cam.frustum_corners()
    np.testing.assert_allclose(corners[0], [-2, -1, 4], atol=1e-12)   # near plane: half height = tan(45) * 1
    np.testing.assert_allclose(corners[6], [20, 10, -5], atol=1e-12)  # far plane, top right
    sphere = scene.add(of.Sphere(center=(1, 2, 3), radius=2))
    assert np.array(sphere.bounding_box()).tolist() == [[-1, 0, 1], [3, 4, 5]]
    plane = scene.add(of.Plane(normal=(0, 1, 0), width=3))
    frame = scene.add(of.Coordsys(size=0.5))
    T = np.eye(4)
    T[:3, 3] = (5, 0, 0)
    frame.transform = T  # placed by its transform, as every object
    assert frame.transform[0, 3] == 5 and np.array(frame.bounding_box()).tolist() == [[0, 0, 0], [0.5, 0.5, 0.5]]
    assert plane.info()["width"] == 3.0 and frame.info() == {"size": 0.5}
    with pytest.raises(ValueError, match="Light.kind must be one of point, directional, spot"):
        light.kind = "laser"
    with pytest.raises(ValueError, match="Sphere.radius must be finite and positive"):
        sphere.radius = -1
    with pytest.raises(ValueError, match="far_plane"):
        of.Camera(near_plane=5, far_plane=1)
    with pytest.raises(ValueError, match="has no parameter 'colour'"):
        of.Light(colour=(1, 0, 0))
    assert light.kind == "spot" and sphere.radius == 2
    other = of.Scene()
    other.replay(scene.script_log())
    assert other.object(light.id).info() == light.info()
    assert other.object(cam.id).info() == cam.info()
    assert [o.type_name for o in other.objects] == ["Light", "Camera", "Sphere", "Plane", "Coordsys"]

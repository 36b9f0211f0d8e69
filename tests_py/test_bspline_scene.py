"""B-splines and primitives in a scene: registered types, recorded and
replayable operations, undo/redo, info. A session replays bit for bit from
the recorder's commands, their JSON and the script log's lines."""
from __future__ import annotations

import json

import numpy as np
import pytest

import openflipper as of
from test_recorder import assert_same as recorder_assert_same, replayed

SPLINES = (of.BSplineCurve, of.BSplineSurface)
PRIMITIVES = (of.Plane, of.Sphere, of.Light, of.Camera, of.Coordsys)


def curve():
    P = [[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 1, 0], [4, 0, 2]]
    return of.BSplineCurve(degree=3, control_points=P)


def spline_state(o) -> dict:
    """Every array a spline holds, as bytes (None where absent)."""
    names = ["control_points", "weights"] + (["knots"] if isinstance(o, of.BSplineCurve) else ["knots_u", "knots_v"])
    parts = ["control_points"] + (["knots"] if isinstance(o, of.BSplineCurve) else ["knots_u", "knots_v"])
    d = {name: None if getattr(o, name) is None else np.asarray(getattr(o, name)).tobytes() for name in names}
    for part in parts:
        d["selection." + part] = np.asarray(getattr(o.selection, part)).tobytes()
    d["selection.parameters"] = np.asarray(o.selection.parameters).tobytes()
    d["degree"] = o.degree
    return d


def state(scene: of.Scene) -> dict:
    out = {}
    for o in scene.objects:
        d = {"type": o.type_name, "name": o.name, "visible": o.visible, "parent": o.parent_id,
             "transform": o.transform.tobytes(), "base_color": o.base_color}
        if isinstance(o, SPLINES):
            d.update(spline_state(o))
        if isinstance(o, PRIMITIVES):
            d["info"] = json.dumps(o.info(), sort_keys=True)
        if isinstance(o, of.TriangleMesh):
            d["points"], d["faces"] = np.asarray(o.points).tobytes(), np.asarray(o.face_indices).tobytes()
        out[o.id] = d
    return out


def assert_same(a: of.Scene, b: of.Scene) -> None:
    recorder_assert_same(a, b, state)


@pytest.fixture(scope="module")
def session(of_data_dir):
    """A loaded NURBS surface, knot insertion, degree elevation, edits through views and
    setters, selections, primitives added and changed, undo/redo; returns the scene."""
    s = of.Scene()
    surf = s.load(of_data_dir / "nurbs" / "Bingol_3D_surface.json")
    if isinstance(surf, of.Group):
        surf = next(o for o in s.objects if isinstance(o, of.BSplineSurface))
    s.plugins.bspline.insert_knot(surf, u=0.3, times=2, direction="u")
    s.plugins.bspline.insert_knot(surf, u=1.0 / 3.0, direction="v")
    s.plugins.bspline.elevate_degree(surf, direction="both")
    s.plugins.bspline.move_control_point(surf, index=5, position=[0.125, 0.5, 1.0 / 7.0], relative=True, weight=1.5)
    surf.control_points[1, 2] += (0.1, 0.2, 0.3)  # a view write, not announced: recorded before the next command
    surf.weights[0, 0] = 0.75
    surf.update(of.Update.GEOMETRY)
    surf.selection.control_points[::3] = True
    surf.selection.knots_v = np.arange(surf.knots_v.size) % 2 == 0
    u0, v0 = surf.domain_u[0], surf.domain_v[0]
    surf.selection.parameters = [[u0, v0], [u0 + 0.1, v0 + 0.2]]
    s.undo(surf)  # the move
    s.redo(surf)
    c = curve()
    c.selection.knots[2] = True  # before the add: travels inside the added object
    c.set_weights(np.linspace(1, 2, 5))
    c.selection.parameters = [0.25, 1.0 / 3.0]
    c = s.add(c)
    c.name = "the curve"
    s.plugins.bspline.refine(c, segments=2)
    c.knots[-4:] = c.knots[-4:]  # an unchanged write records nothing
    c.control_points[0] = (-1, -1, -1)
    c.set_weights(None)  # back to polynomial
    s.undo(c)
    s.plugins.bspline.fit_curve(np.c_[np.linspace(0, 1, 30), np.sin(np.linspace(0, 3, 30)), np.zeros(30)], degree=3, count=8)
    s.plugins.bspline.to_mesh(surf, tolerance=1e-2)
    light = s.add(of.Light(kind="directional", direction=(0, -1, -1)))
    light.kind = "spot"
    light.spot_angle = 20
    light.position = (1.0 / 3.0, 2, 3)
    with pytest.raises(ValueError):
        light.intensity = -1  # refused: records nothing
    cam = s.add(of.Camera(position=(0, 0, 5), fovy=60))
    cam.aspect = 16 / 9
    s.undo(cam)
    s.redo(cam)
    s.add(of.Sphere(center=(1, 2, 3), radius=0.1 + 0.2))
    plane = s.add(of.Plane(normal=(0, 1, 0), width=3))
    plane.height = 2.5
    s.undo(plane)
    frame = s.add(of.Coordsys(size=0.5))
    T = np.eye(4)
    T[:3, 3] = (5, 0, 1e-17)
    frame.transform = T
    return s


def test_types_are_registered_with_encode_and_decode_hooks(scene):
    of.plugins.ensure_loaded()
    names = of._core.type_names()
    objects = [curve(), of.BSplineSurface(degree=1, control_points=np.zeros((2, 2, 3))), of.Plane(), of.Sphere(),
               of.Light(), of.Camera(), of.Coordsys()]
    for obj in objects:
        assert obj.type_name in names
        scene.add(obj)
        assert scene.commands()[-1].op == "add"
        assert scene.commands()[-1].to_json()["object"]["type"] == obj.type_name  # the add carries the encoded object


def test_session_replays_bit_for_bit_from_commands_json_and_lines(session):
    commands = session.commands()
    assert_same(session, replayed(commands))
    assert_same(session, replayed(json.loads(json.dumps([c.to_json() for c in commands]))))
    lines = session.script_log()
    assert len(lines) == len(commands)
    again = replayed(lines)
    assert_same(session, again)
    assert again.script_log() == lines


def test_the_session_records_one_command_per_change(session):
    ops = [c.op for c in session.commands()]
    assert ops.count("undo") == 4 and ops.count("redo") == 2
    labels = [c.label for c in session.commands()]
    for fn in ("bspline.insert_knot", "bspline.elevate_degree", "bspline.move_control_point", "bspline.refine",
               "bspline.fit_curve", "bspline.to_mesh", "primitive_objects.set_light", "primitive_objects.set_camera",
               "primitive_objects.set_plane"):
        assert fn in labels, fn
    assert labels.count("primitive_objects.set_light") == 3  # the refused intensity is not among them
    writes = [c.params["name"] for c in session.commands() if c.op == "write"]
    assert {"control_points", "weights", "selection.control_points"} <= set(writes)
    set_arrays = [c.params["name"] for c in session.commands() if c.op == "set_array"]
    assert {"selection.knots_v", "selection.parameters", "weights"} <= set(set_arrays)
    assert "knots" not in writes  # unchanged bytes
    log = session.script_log()
    assert any(line.startswith("scene.plugins.bspline.insert_knot(obj=scene.object(1), u=0.3, times=2") for line in log), log


def test_undo_in_a_replayed_session_restores_the_state_before_the_change(session):
    commands = session.commands()
    last = max(i for i, c in enumerate(commands) if c.label == "primitive_objects.set_light")
    before = replayed(commands[:last])
    again = replayed(commands)
    light_id = commands[last].args["obj"]
    assert again.object(light_id).position == (1.0 / 3.0, 2.0, 3.0)
    again.undo(again.object(light_id))
    assert again.object(light_id).info() == before.object(light_id).info()
    assert again.object(light_id).position != (1.0 / 3.0, 2.0, 3.0)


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


def test_selection_assignments_are_recorded(scene):
    c = scene.add(curve())
    c.selection.control_points = [True, False, True, False, False]
    c.selection.parameters = [0.25]
    with pytest.raises(ValueError, match="parameter"):
        c.selection.parameters = [2.0]  # outside the domain: refused, nothing recorded
    ops = [(cmd.op, cmd.params.get("name")) for cmd in scene.commands()]
    assert ops[-2:] == [("set_array", "selection.control_points"), ("set_array", "selection.parameters")]
    other = replayed(scene.script_log())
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
    sphere.radius = 3
    scene.undo(sphere)  # a parameter change is an undo step
    assert sphere.radius == 2
    loose = of.Sphere(radius=1)
    loose.radius = 4  # not in a scene: set directly
    assert loose.radius == 4
    other = replayed(scene.script_log())
    assert other.object(light.id).info() == light.info()
    assert other.object(cam.id).info() == cam.info()
    assert other.object(sphere.id).info() == sphere.info()
    assert [o.type_name for o in other.objects] == ["Light", "Camera", "Sphere", "Plane", "Coordsys"]

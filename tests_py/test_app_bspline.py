"""B-splines and primitive objects in the desktop app (under Xvfb, as tests_py/test_app.py): the
object list shows their types, the View menu offers a B-spline's own draw modes and draws them,
the selection toolbar offers control points, knots and parameters for a B-spline target, the
toolbox has the bspline plug-in's operations, and one run from the toolbox (a job) edits the curve
as the same call does headless; primitives draw in the window as they do headless."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

W, H = 200, 150

DRIVE = r"""
app.window.view_size = (W, H)
P = np.array([[-0.9, -0.3, 0], [-0.6, 0.5, 0], [-0.2, -0.5, 0], [0.1, 0.45, 0], [0.4, -0.4, 0], [0.7, 0.3, 0], [0.9, -0.2, 0]])
curve = app.scene.add(of.BSplineCurve(degree=3, control_points=P, knots=[0, 0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1, 1]))
curve.name = "wave"
net = np.zeros((5, 4, 3))
net[..., 0], net[..., 1] = np.meshgrid(np.linspace(-0.8, 0.8, 5), np.linspace(-0.6, 0.6, 4), indexing="ij")
net[..., 2] = 0.3 * np.cos(net[..., 0]) * np.cos(net[..., 1])
surface = app.scene.add(of.BSplineSurface(degree=(3, 3), control_points=net))
surface.name = "dome"
sphere = app.scene.add(of.Sphere(center=(0.2, -0.1, 0), radius=0.5))
light = app.scene.add(of.Light(kind="directional", direction=(0, -1, -1)))
app.process_events(0.1)
out["object_types"] = app.window.object_types()

# only the curve is a target: the toolbar and the toolbox act on it
for o in app.scene.objects:
    app.test.object_list_check(o.id, "target", o.id == curve.id)
out["primitives"] = app.window.selection_primitives
out["toolbox"] = app.window.toolbox_functions

# its draw modes in the View menu, drawn alone
for o in (surface, sphere, light):
    app.test.object_list_check(o.id, "visible", False)
vp = app.view.viewports[0]
vp.camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0))
vp.view_all()
vp.camera.orthographic()
vp.draw_mode = "wireframe"
np.save(f"{OUT_DIR}/curve.npy", app.window.snapshot_view(0))
app.test.menu("View/Draw modes/control_points")
out["draw_mode"] = vp.draw_mode
np.save(f"{OUT_DIR}/curve_and_points.npy", app.window.snapshot_view(0))
cam = vp.camera
out["camera"] = {"eye": cam.eye, "center": cam.center, "up": cam.up, "half_height": cam.ortho_half_height}

# an operation from the toolbox (a job), recorded and undoable
out["insert"] = app.test.run_toolbox("bspline", "insert_knot", {"u": "0.25", "times": "2"}, 60)
out["knots"] = np.asarray(curve.knots).tolist()
out["control_points"] = np.asarray(curve.control_points).tolist()
out["log"] = app.scene.script_log()[-1]

# the sphere alone, shaded
app.test.object_list_check(curve.id, "visible", False)
app.test.object_list_check(sphere.id, "visible", True)
vp.draw_mode = "smooth"
np.save(f"{OUT_DIR}/sphere.npy", app.window.snapshot_view(0))
"""


@pytest.fixture(scope="module")
def bspline_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_bspline")
    head = f"OUT_DIR = {str(tmp)!r}\nW, H = {W}, {H}\n"
    return tmp, run_app_script(display, tmp, [], head + DRIVE)


def headless_scene():
    scene = of.Scene()
    P = np.array([[-0.9, -0.3, 0], [-0.6, 0.5, 0], [-0.2, -0.5, 0], [0.1, 0.45, 0], [0.4, -0.4, 0], [0.7, 0.3, 0], [0.9, -0.2, 0]])
    curve = scene.add(of.BSplineCurve(degree=3, control_points=P, knots=[0, 0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1, 1]))
    add_hidden_light(scene)
    return scene, curve


def add_hidden_light(scene):
    """The app's scene has this light, hidden (whether a hidden light still lights is the renderers' business)."""
    scene.add(of.Light(kind="directional", direction=(0, -1, -1))).visible = False


def app_camera_view(scene, cam, mode):
    """A headless view through the app's orthographic camera (its place and visible height)."""
    v = scene.view(W, H)
    v.camera.look_at(cam["eye"], cam["center"], cam["up"])
    v.camera.orthographic()
    v.camera.zoom(v.camera.ortho_half_height / cam["half_height"])
    v.draw_mode = mode
    return v


def differing(a, b, levels=2) -> int:
    return int((np.abs(a.astype(int) - b.astype(int)).max(axis=-1) > levels).sum())


def test_the_object_list_shows_the_new_types(bspline_run):
    _, r = bspline_run
    types = {name: t for name, t in r["object_types"]}
    assert types["wave"] == "BSplineCurve" and types["dome"] == "BSplineSurface"
    assert sorted(t for _, t in r["object_types"]) == ["BSplineCurve", "BSplineSurface", "Light", "Sphere"]


def test_the_toolbar_and_toolbox_offer_what_a_bspline_has(bspline_run):
    _, r = bspline_run
    assert set(r["primitives"]) == set(of.Scene.selectors()["BSplineCurve"]) == {"control_point", "knot", "point", "parameter"}
    assert {"bspline.insert_knot", "bspline.refine", "bspline.elevate_degree", "bspline.move_control_point",
            "bspline.to_mesh"} <= set(r["toolbox"])


def test_the_view_menu_draws_a_bsplines_own_draw_mode(bspline_run):
    tmp, r = bspline_run
    assert r["draw_mode"] == "wireframe+control_points"
    scene, _ = headless_scene()
    for tag, mode in (("curve", "wireframe"), ("curve_and_points", "wireframe+control_points")):
        shot, reference = np.load(tmp / f"{tag}.npy"), app_camera_view(scene, r["camera"], mode).snapshot()
        assert differing(shot, reference) <= 0.003 * W * H, tag
    assert differing(np.load(tmp / "curve.npy"), np.load(tmp / "curve_and_points.npy")) > 20  # the points show


def test_an_operation_from_the_toolbox_edits_the_curve_as_headless(bspline_run):
    _, r = bspline_run
    assert r["insert"]["state"] == "finished", r["insert"]
    scene, curve = headless_scene()
    scene.plugins.bspline.insert_knot(curve, u=0.25, times=2)
    np.testing.assert_array_equal(np.asarray(r["knots"]), np.asarray(curve.knots))
    np.testing.assert_array_equal(np.asarray(r["control_points"]), np.asarray(curve.control_points))
    assert r["log"].startswith("scene.plugins.bspline.insert_knot(")


def test_a_primitive_draws_in_the_window_as_headless(bspline_run):
    tmp, r = bspline_run
    scene = of.Scene()
    scene.add(of.Sphere(center=(0.2, -0.1, 0), radius=0.5))
    add_hidden_light(scene)
    v = app_camera_view(scene, r["camera"], "smooth")
    shot = np.load(tmp / "sphere.npy")
    assert (shot[..., :3] != shot[0, 0, :3]).any(axis=-1).mean() > 0.05
    assert differing(shot, v.snapshot()) <= 0.003 * W * H

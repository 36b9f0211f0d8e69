"""Devices in the desktop app (under its own Xvfb, as tests_py/test_app.py):
a recorded pointing device (a pose's yaw/pitch moves the pointer, a button
is the left mouse button) makes the same lasso selection and the same
toggle pick as the equivalent QTest mouse events; interceptors see both and
tell them apart by their source; the Devices panel lists the kinds and
edits the window's mapping."""
from __future__ import annotations

import pytest

from test_app import display, run_app_script  # noqa: F401 - fixtures and the runner of the app tests

LASSO = [(150, 110), (330, 95), (360, 250), (240, 300), (120, 240)]
CLICK = (250, 190)

DRIVE = r"""
import math, tempfile
from trimesh import transformations as tf

K = 10.0   # pixels per degree


def wand_recording(path, points, t0=0.0):
    '''A pointing device's session: poses whose yaw/pitch put the pointer on the points, button 1 held between.'''
    (x0, y0), events, t = points[0], [], t0

    def pose(x, y):
        yaw, pitch = -(x - x0) / K, -(y - y0) / K
        q = tf.quaternion_multiply(tf.quaternion_about_axis(math.radians(yaw), (0, 1, 0)),
                                   tf.quaternion_about_axis(math.radians(pitch), (1, 0, 0)))
        return of.devices.DeviceEvent("pose", t, "wand", 0, position=(0, 0, 0), orientation=tuple(q))

    events.append(pose(x0, y0))
    t += 0.02
    events.append(of.devices.DeviceEvent("button", t, "wand", 1, value=1))
    for x, y in points[1:]:
        t += 0.02
        events.append(pose(x, y))
    t += 0.02
    events.append(of.devices.DeviceEvent("button", t, "wand", 1, value=0))
    return of.devices.write_recording(path, [(e.time - t0, e) for e in events], device="wand")


def play(path, view, start):
    m = of.devices.Mapping()
    m.bind(of.devices.MouseMove(px_per_degree=K, start=start), device="wand", kind="pose")
    m.bind(of.devices.MouseButton("left"), device="wand", id=1)
    of.devices.view_pointer(view).x, of.devices.view_pointer(view).y = 5.0, 5.0   # viewport 0's pointer
    m.attach(view)
    with of.devices.ReplayDevice(str(path)).attach(app.scene) as dev:   # at its original timing
        while not dev.wait_finished(0.01):
            app.process_events(0.01)
    app.process_events(0.2)                                             # the pump delivers the rest
    m.detach()


scene = app.scene
mesh = scene.objects[0]
app.window.view_size = (480, 360)
app.process_events(0.2)
v = app.view                     # the window's View; its viewport 0 is the one the bindings act on
v.camera.look_at((0, 0, 1), (0, 0, 0), (0, 1, 0))
v.viewports[0].view_all()
sources = []
spy = of.input.intercept(lambda e: sources.append((e.type, e.source)) and False)
tmp = tempfile.mkdtemp()

app.window.set_selection_tool("face", "volume_lasso")
play(wand_recording(tmp + "/lasso.jsonl", LASSO), v, LASSO[0])
out["device_lasso"] = np.flatnonzero(mesh.selection.faces).tolist()
out["device_log"] = scene.script_log()[-1]
scene.plugins.selection.clear_selection(mesh, primitive="face")
app.test.lasso(0, LASSO)
out["qtest_lasso"] = np.flatnonzero(mesh.selection.faces).tolist()
out["qtest_log"] = scene.script_log()[-1]
scene.plugins.selection.clear_selection(mesh, primitive="face")

app.window.set_selection_tool("face", "toggle", mode="toggle")
play(wand_recording(tmp + "/click.jsonl", [CLICK]), v, CLICK)
out["device_toggle"] = np.flatnonzero(mesh.selection.faces).tolist()
scene.plugins.selection.clear_selection(mesh, primitive="face")
app.test.click(0, *CLICK)
out["qtest_toggle"] = np.flatnonzero(mesh.selection.faces).tolist()
app.window.set_selection_tool("face", "")
spy.remove()
out["press_sources"] = sorted({s for t, s in sources if t == "mouse_press"})

eat = of.input.intercept(lambda e: e.type == "wheel")
d0 = np.linalg.norm(np.subtract(v.camera.eye, v.camera.center))
app.test.wheel(0, 240, 180, 3)
out["wheel_eaten"] = float(np.linalg.norm(np.subtract(v.camera.eye, v.camera.center)) / d0)
eat.remove()

panel = of.devices.app_panel
out["panel_kinds"] = [r[1] for r in panel.device_rows() if r[0] == "kind"]
panel.add_binding('{"device": "pad", "kind": "button", "id": 304, "action": "mouse_button", "button": "right"}')
panel.save(tmp + "/mapping.json")
panel.load(tmp + "/mapping.json")
out["panel_bindings"] = panel.binding_rows()
try:
    panel.add_binding('{"action": "teleport"}')
except ValueError as exc:
    out["panel_error"] = str(exc)
out["errors"] = app.window.log_records(40)
"""


@pytest.fixture(scope="module")
def device_run(display, tmp_path_factory, data_dir):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_devices")
    script = DRIVE.replace("LASSO", repr(LASSO)).replace("CLICK", repr(CLICK))
    return run_app_script(display, tmp, [data_dir / "meshes" / "bunny.off"], script)


def test_a_device_lasso_selects_what_the_mouse_lasso_selects(device_run):
    r = device_run
    assert len(r["device_lasso"]) > 100
    assert r["device_lasso"] == r["qtest_lasso"]
    assert r["device_log"] == r["qtest_log"] and "select" in r["device_log"]   # logged as the mouse's selection


def test_a_device_click_toggles_the_face_the_mouse_click_toggles(device_run):
    assert len(device_run["device_toggle"]) == 1 and device_run["device_toggle"] == device_run["qtest_toggle"]


def test_interceptors_see_device_and_mouse_input_and_may_consume_it(device_run):
    assert device_run["press_sources"] == ["device:wand", "mouse"]
    assert device_run["wheel_eaten"] == pytest.approx(1.0)


def test_the_devices_panel_lists_kinds_and_edits_the_mapping(device_run):
    r = device_run
    assert {"serial", "spacenav", "evdev", "replay"} <= set(r["panel_kinds"])
    assert [row[:4] for row in r["panel_bindings"]] == [["pad", "button", "304", "mouse_button"]]
    assert "teleport" in r["panel_error"]
    assert not [e for e in r["errors"] if "devices" in str(e)]

"""Device events driving views: the camera action on a recorded 6-DOF stream
against the camera path integrated independently in numpy (trimesh's
rotation matrices), moving objects, devices mapped to mouse and keys through
the headless input path, and interceptors that see and consume input first."""
from __future__ import annotations

import math

import numpy as np
import pytest
from trimesh import transformations as tf

import openflipper as of

W, H = 400, 300


@pytest.fixture
def view():
    scene = of.Scene()
    verts = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    scene.add(of.TriangleMesh.from_arrays(verts, faces))
    v = scene.view(W, H)
    v.camera.look_at((1.0, 2.0, 6.0), (0.2, 0, 0), (0, 1, 0))
    return v


def unit(v):
    return v / np.linalg.norm(v)


def rot(axis, deg):
    return tf.rotation_matrix(math.radians(deg), axis)[:3, :3]


class NumpyCamera:
    """Camera.orbit / pan / zoom and the camera action's roll, written out again."""

    def __init__(self, eye, center, up, fovy, height):
        self.eye, self.center, self.up = (np.array(v, float) for v in (eye, center, up))
        self.fovy, self.height = fovy, height

    def orbit(self, yaw, pitch):
        off = rot(self.up, -yaw) @ (self.eye - self.center)
        right = unit(np.cross(-off, self.up))
        r = rot(right, -pitch)
        self.eye, self.up = self.center + r @ off, unit(r @ self.up)

    def roll(self, deg):
        self.up = unit(rot(self.center - self.eye, deg) @ self.up)

    def pan(self, dx, dy):
        f = unit(self.center - self.eye)
        right = unit(np.cross(f, self.up))
        u = np.cross(right, f)
        per_px = 2 * np.linalg.norm(self.center - self.eye) * math.tan(math.radians(self.fovy) / 2) / self.height
        t = -right * dx * per_px + u * dy * per_px
        self.eye, self.center = self.eye + t, self.center + t

    def zoom(self, factor):
        self.eye = self.center + (self.eye - self.center) / factor


def motion_stream(n=300, seed=5):
    """A 3D mouse session at about 60 Hz with jittered timestamps and a gap (held still)."""
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.012, 0.022, n))
    t[150:] += 0.4                                            # a pause: dt capped at max_dt
    phase = np.linspace(0, 2 * np.pi, n)
    trans = np.stack([0.6 * np.sin(phase), 0.4 * np.cos(2 * phase), 0.5 * np.sin(3 * phase)], 1)
    rots = np.stack([0.5 * np.cos(phase), 0.8 * np.sin(phase), 0.3 * np.sin(2 * phase)], 1)
    trans[200:220] = rots[200:220] = 0                        # released
    return [(float(t[i] - t[0]), of.devices.DeviceEvent("motion", float(t[i]), "spacenav", 0, position=tuple(trans[i]),
                                                        orientation=tuple(rots[i]))) for i in range(n)]


def test_a_recorded_motion_stream_moves_the_camera_along_the_numpy_path(view, tmp_path):
    stream = motion_stream()
    path = of.devices.write_recording(tmp_path / "spacenav.jsonl", stream, device="spacenav", kind="spacenav")
    action = of.devices.CameraAction(rotate_speed=120, pan_speed=300, zoom_speed=0.8, max_dt=0.1)
    cam = view.camera
    ref = NumpyCamera(cam.eye, cam.center, cam.up, cam.fovy_deg, H)
    m = of.devices.Mapping()
    m.bind(action, device="spacenav", kind="motion")
    m.attach(view)
    path_seen = []
    of.devices.subscribe(view.scene, lambda e: path_seen.append((cam.eye, cam.center, cam.up)))
    with of.devices.ReplayDevice(str(path), speed=0).attach(view.scene) as dev:
        assert dev.wait_finished(10)
    assert view.scene.process_events() == len(stream)
    assert len(path_seen) == len(stream)
    for i, (_, e) in enumerate(stream):
        if i:
            prev = stream[i - 1][1]
            dt = min(e.time - prev.time, 0.1)                  # the previous velocity, held for dt
            tx, ty, tz = prev.position
            rx, ry, rz = prev.orientation
            if rx or ry:
                ref.orbit(120 * ry * dt, 120 * rx * dt)
            if rz:
                ref.roll(120 * rz * dt)
            if tx or ty:
                ref.pan(300 * tx * dt, -300 * ty * dt)
            if tz:
                ref.zoom(math.exp(0.8 * tz * dt))
        for got, want in zip(path_seen[i], (ref.eye, ref.center, ref.up)):
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9)
    assert np.linalg.norm(np.subtract(path_seen[-1][0], path_seen[0][0])) > 0.5   # it did move


def test_a_held_stick_keeps_moving_the_camera_on_tick(view):
    m = of.devices.Mapping()
    m.bind(of.devices.CameraAction(rotate_speed=90, axes={0: "yaw"}), device="pad")
    m.attach(view)
    eye0 = np.array(view.camera.eye)
    m.handle(of.devices.DeviceEvent("axis", 10.0, "pad", 0, value=1.0))
    m.tick(10.05)
    m.tick(10.10)                                              # 0.1 s at full deflection: 9 degrees of yaw
    ref = NumpyCamera(eye0, view.camera.center, (0, 1, 0), 45, H)
    ref.orbit(4.5, 0)
    ref.orbit(4.5, 0)
    np.testing.assert_allclose(view.camera.eye, ref.eye, atol=1e-9)
    m.handle(of.devices.DeviceEvent("axis", 10.2, "pad", 0, value=0.0))   # released: applies the last 0.1 s
    eye1 = np.array(view.camera.eye)
    m.tick(11.0)
    np.testing.assert_allclose(view.camera.eye, eye1)


def test_move_object_turns_the_targets_about_their_center_and_logs_once(view):
    scene = view.scene
    mesh = scene.objects[0]
    mesh.target = True
    n_log = len(scene.script_log())
    m = of.devices.Mapping()
    m.bind(of.devices.ObjectAction(translate_speed=0.5, rotate_speed=90), device="*")
    m.attach(view)
    for i in range(11):                                        # 10 steps of 0.1 s: yaw 90 degrees in all
        m.handle(of.devices.DeviceEvent("motion", i * 0.1, "sn", position=(0, 0, 0), orientation=(0, 1, 0)))
    cam = view.camera
    up = np.array(cam.up)
    back = unit(np.subtract(cam.eye, cam.center))
    right = unit(np.cross(up, back))
    up = np.cross(back, right)
    expected = np.eye(4)
    expected[:3, :3] = rot(up, 90)                             # about the cube's center, the origin
    np.testing.assert_allclose(mesh.transform, expected, atol=1e-9)
    assert len(scene.script_log()) == n_log
    m.detach()
    assert len(scene.script_log()) == n_log + 1 and ".transform = " in scene.script_log()[-1]
    assert scene.commands()[-1].op == "set" and scene.commands()[-1].params["property"] == "transform"
    for source in (scene.script_log(), scene.commands()):      # the log replays the device's result bit for bit
        again = of.Scene()
        ids = again.replay(source)
        moved = again.object(ids[mesh.id])
        assert np.array_equal(moved.transform, mesh.transform)
        assert np.array_equal(moved.points, mesh.points)


def test_unrecorded_is_per_scope_and_records_again_after(view):
    scene = view.scene
    mesh = scene.objects[0]
    n = len(scene.commands())
    with scene._unrecorded():
        mesh.name = "quiet"
        mesh.transform = np.diag([2.0, 2.0, 2.0, 1.0])
    assert len(scene.commands()) == n and mesh.name == "quiet"
    mesh.name = "loud"
    assert len(scene.commands()) == n + 1 and scene.commands()[-1].params["value"] == "loud"


def test_a_device_mapped_to_the_mouse_navigates_like_a_mouse(view):
    """A pose's yaw/pitch moves the pointer, a button drags: the same camera as the same drag sent as mouse input."""
    twin = view.scene.view(W, H)
    twin.camera.look_at(view.camera.eye, view.camera.center, view.camera.up)
    m = of.devices.Mapping()
    m.bind(of.devices.MouseMove(px_per_degree=10, start=(200, 150)), device="wand", kind="pose")
    m.bind(of.devices.MouseButton("left"), device="wand", id=1)
    m.attach(view)
    seen = []
    with of.input.intercept(lambda e: seen.append((e.type, e.x, e.y, e.button, e.source)) and False, priority=5):
        events = [of.devices.DeviceEvent("pose", 0.0, "wand", 0, position=(0, 0, 0), orientation=(1, 0, 0, 0)),
                  of.devices.DeviceEvent("button", 0.1, "wand", 1, value=1)]
        for k in range(1, 6):   # turn left 2 degrees and up 1 per step: the pointer goes left 20 px, up 10 px
            q = tf.quaternion_multiply(tf.quaternion_about_axis(math.radians(2 * k), (0, 1, 0)),
                                       tf.quaternion_about_axis(math.radians(1 * k), (1, 0, 0)))
            events.append(of.devices.DeviceEvent("pose", 0.1 + 0.1 * k, "wand", 0, position=(0, 0, 0), orientation=tuple(q)))
        events.append(of.devices.DeviceEvent("button", 0.8, "wand", 1, value=0))
        for e in events:
            m.handle(e)
    moves = [s for s in seen if s[0] == "mouse_move"]
    assert [s[0] for s in seen] == ["mouse_press"] + ["mouse_move"] * 5 + ["mouse_release"]
    assert all(s[4] == "device:wand" for s in seen) and seen[0][3] == "left"
    for k, (_, x, y, _, _) in enumerate(moves, 1):
        assert x == pytest.approx(200 - 20 * k, abs=1e-6) and y == pytest.approx(150 - 10 * k, abs=1e-6)
    # the same drag as mouse input on the twin view
    twin.send_input(of.input.InputEvent("mouse_press", 0, 200, 150, button="left"))
    for _, x, y, _, _ in moves:
        twin.send_input(of.input.InputEvent("mouse_move", 0, x, y))
    twin.send_input(of.input.InputEvent("mouse_release", 0, moves[-1][1], moves[-1][2], button="left"))
    np.testing.assert_allclose(view.camera.eye, twin.camera.eye, atol=1e-12)
    assert np.linalg.norm(np.subtract(view.camera.eye, (1.0, 2.0, 6.0))) > 0.1


def test_interceptors_see_input_first_and_may_consume_it(view):
    order = []
    eye0 = view.camera.eye
    low = of.input.intercept(lambda e: order.append("low") or False, priority=-1)
    high = of.input.intercept(lambda e: order.append("high") or e.button == "right", priority=3)
    try:
        assert view.send_input(of.input.InputEvent("mouse_press", 0, 10, 10, button="right")) is True
        assert order == ["high"]
        assert view.send_input(of.input.InputEvent("mouse_move", 0, 40, 10)) is False
        assert order == ["high", "high", "low"]
        assert view.camera.eye == eye0                         # the press was eaten: no drag
        view.send_input(of.input.InputEvent("key_press", 0, key=of.input.key_code("Left")))
        assert view.camera.eye != eye0                         # arrow keys orbit
    finally:
        high.remove()
        low.remove()
    assert of.input.input_interceptor_count() == 0


def test_an_interceptor_that_raises_is_logged_and_skipped(view):
    def broken(e):
        raise RuntimeError("boom")

    with of.input.intercept(broken):
        assert view.send_input(of.input.InputEvent("wheel", 0, 5, 5, wheel_steps=1)) is False
    with pytest.raises(ValueError, match="not one of"):
        of.input.InputEvent("double_click")
    with pytest.raises(ValueError, match="shift, ctrl, alt"):
        of.input.InputEvent("mouse_press", modifiers="hyper")
    with pytest.raises(ValueError, match="unknown key"):
        of.input.key_code("NoSuchKey")


def test_keys_and_wheel_from_device_buttons(view):
    m = of.devices.Mapping()
    m.bind(of.devices.KeyAction("Right"), device="pad", id=3)
    m.bind(of.devices.WheelAction(steps=2), device="pad", id=4)
    m.attach(view)
    eye0 = np.array(view.camera.eye)
    d0 = np.linalg.norm(eye0 - view.camera.center)
    m.handle(of.devices.DeviceEvent("button", 0, "pad", 4, value=1))
    assert np.linalg.norm(np.subtract(view.camera.eye, view.camera.center)) == pytest.approx(d0 / 1.15 ** 2)
    ref = NumpyCamera(view.camera.eye, view.camera.center, view.camera.up, 45, H)
    ref.orbit(10, 0)                                           # the Right arrow key: orbit by 10 degrees
    m.handle(of.devices.DeviceEvent("button", 0, "pad", 3, value=1))
    m.handle(of.devices.DeviceEvent("button", 0.1, "pad", 3, value=0))
    np.testing.assert_allclose(view.camera.eye, ref.eye, atol=1e-9)

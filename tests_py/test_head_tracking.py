"""Head tracking: the off-axis camera against Kooima's generalized perspective
projection written out in numpy, the screen-plane invariance (a point on the
screen lands on the same pixel from every head position), the HeadTracking
action on a recorded pose stream, stereo eyes, and objects attached to a
marker (against a real motion-capture recording, CMU 01_01, converted with
trimesh's transformations as the independent reference)."""
from __future__ import annotations

import numpy as np
import pytest
from trimesh import transformations as tf

import openflipper as of

W, H = 520, 320
SCREEN = of.devices.Screen.from_size(0.52, 0.32, center=(0.1, 1.2, -0.3), right=(0.96, 0.0, 0.28), up=(0.0, 1.0, 0.0))


def kooima(pa, pb, pc, pe, n, f):
    """P M^T T of Kooima, 'Generalized Perspective Projection' (2008), section 4."""
    pa, pb, pc, pe = (np.asarray(v, float) for v in (pa, pb, pc, pe))
    vr = (pb - pa) / np.linalg.norm(pb - pa)
    vu = (pc - pa) / np.linalg.norm(pc - pa)
    vn = np.cross(vr, vu)
    vn /= np.linalg.norm(vn)
    va, vb, vc = pa - pe, pb - pe, pc - pe
    d = -va @ vn
    l, r = (vr @ va) * n / d, (vr @ vb) * n / d
    b, t = (vu @ va) * n / d, (vu @ vc) * n / d
    P = np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                  [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                  [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                  [0, 0, -1, 0]])
    M = np.eye(4)
    M[0, :3], M[1, :3], M[2, :3] = vr, vu, vn
    T = np.eye(4)
    T[:3, 3] = -pe
    return P @ M @ T


def heads(n=12, seed=3):
    center, right, up, normal = SCREEN.frame
    rng = np.random.default_rng(seed)
    return [center + normal * rng.uniform(0.3, 1.2) + right * rng.uniform(-0.6, 0.6) + up * rng.uniform(-0.4, 0.4)
            for _ in range(n)]


@pytest.fixture
def view():
    scene = of.Scene()
    scene.add(of.TriangleMesh.from_arrays(np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0.5]], float), np.array([[0, 1, 2]])))
    v = scene.view(W, H)
    v.camera.look_at((0.3, 0.2, 4.0), (0, 0, 0), (0, 1, 0))
    return v


def test_the_free_functions_are_kooimas_formula():
    for pe in heads():
        ours = of._core.off_axis_projection(*SCREEN.corners, pe, 0.05, 20.0) @ of._core.off_axis_view(*SCREEN.corners, pe)
        np.testing.assert_allclose(ours, kooima(*SCREEN.corners, pe, 0.05, 20.0), rtol=1e-12, atol=1e-12)


def test_the_camera_matrix_is_kooimas_formula_for_each_head_position(view):
    cam = view.camera
    cam.off_axis(*SCREEN.corners, heads(1, seed=9)[0])
    for pe in heads():
        cam.set_tracked_eye(pe)
        P = cam.projection_matrix
        n, f = P[2, 3] / (P[2, 2] - 1), P[2, 3] / (P[2, 2] + 1)   # the camera's near/far, refitted per eye
        assert 0 < n < f
        room = P @ cam.view_matrix @ cam.world_from_room          # room (tracker) -> clip
        np.testing.assert_allclose(room, kooima(*SCREEN.corners, pe, n, f), rtol=1e-9, atol=1e-9)


def test_a_point_on_the_screen_lands_on_the_same_pixel_from_every_head(view):
    cam = view.camera
    cam.off_axis(*SCREEN.corners, heads(1)[0])
    pa, pb, pc = (np.asarray(v) for v in SCREEN.corners)
    uv = [(u, v) for u in (0.0, 0.13, 0.5, 0.87, 1.0) for v in (0.0, 0.31, 0.5, 1.0)]
    world = cam.world_from_room
    for pe in heads():
        cam.set_tracked_eye(pe)
        for u, v in uv:
            p = world @ np.append(pa + u * (pb - pa) + v * (pc - pa), 1.0)
            x, y, _ = cam.project(p[:3])
            assert x == pytest.approx(u * W, abs=1e-6) and y == pytest.approx((1 - v) * H, abs=1e-6)


def test_at_the_nominal_eye_the_image_is_the_cameras_own(view):
    cam = view.camera
    center, _, _, normal = SCREEN.frame
    nominal = center + 0.6 * normal
    fovy = np.degrees(2 * np.arctan(0.16 / 0.6))
    cam.perspective(fovy)
    pts = np.random.default_rng(1).uniform(-1, 1, (20, 3))
    before = [cam.project(p) for p in pts]
    cam.off_axis(*SCREEN.corners, nominal)
    assert cam.is_off_axis and cam.fovy_deg == pytest.approx(fovy)
    after = [cam.project(p) for p in pts]
    np.testing.assert_allclose(np.array(after)[:, :2], np.array(before)[:, :2], atol=1e-6)
    # orbit still moves the camera: the room goes with it, the screen plane stays put on the image
    cam.orbit(20, 5)
    assert not np.allclose([cam.project(p)[:2] for p in pts], np.array(before)[:, :2])
    cam.perspective(45)
    assert not cam.is_off_axis


def test_eyes_behind_the_screen_and_degenerate_screens_are_refused(view):
    cam = view.camera
    center, _, _, normal = SCREEN.frame
    with pytest.raises(ValueError, match="in front"):
        cam.off_axis(*SCREEN.corners, center - 0.5 * normal)
    cam.off_axis(*SCREEN.corners, center + 0.5 * normal)
    with pytest.raises(ValueError, match="not in front"):
        cam.set_tracked_eye(center - 0.1 * normal)
    with pytest.raises(ValueError, match="positive size"):
        cam.off_axis((0, 0, 0), (0, 0, 0), (0, 1, 0), (0, 0, 1))
    with pytest.raises(ValueError, match="perpendicular"):
        cam.off_axis((0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0, 0, 1))


def pose_stream(positions, quats, t0=0.0, rate=60.0, device="tracker", sensor=0):
    return [(i / rate, of.devices.DeviceEvent("pose", t0 + i / rate, device, sensor, position=tuple(p), orientation=tuple(q)))
            for i, (p, q) in enumerate(zip(positions, quats))]


def test_head_tracking_follows_a_recorded_head_and_skips_poses_behind_the_screen(view, tmp_path):
    center, right, up, normal = SCREEN.frame
    ts = np.linspace(0, 1, 40)
    positions = [center + normal * (0.6 + 0.2 * np.sin(3 * t)) + right * 0.3 * np.cos(2 * t) for t in ts]
    positions[25] = center - 0.2 * normal                     # a glitch behind the screen
    quats = [tf.quaternion_about_axis(0.3 * t, (0, 1, 0)) for t in ts]   # (w, x, y, z)
    path = of.devices.write_recording(tmp_path / "head.jsonl", pose_stream(positions, quats), device="tracker")
    action = of.devices.HeadTracking(screen=SCREEN, eye="left", ipd=0.07, offset=(0, 0.02, -0.05))
    m = of.devices.Mapping()
    m.bind(action, device="tracker", id=0)
    m.attach(view)
    seen = []
    of.devices.subscribe(view.scene, lambda e: seen.append(np.array(view.camera.tracked_eye)))
    with of.devices.ReplayDevice(str(path), speed=0).attach(view.scene) as dev:
        assert dev.wait_finished(10)
    view.scene.process_events()
    assert len(seen) == 40 and action.skipped == 1
    for i, (p, q) in enumerate(zip(positions, quats)):
        if i == 25:
            np.testing.assert_allclose(seen[i], seen[i - 1])      # kept the last good eye
            continue
        rot = tf.quaternion_matrix(q)[:3, :3]
        expected = np.asarray(p) + rot @ np.array([0, 0.02, -0.05]) - 0.035 * rot[:, 0]
        np.testing.assert_allclose(seen[i], expected, atol=1e-12)
    m.detach()
    assert not view.camera.is_off_axis


def test_stereo_eyes_each_see_the_screen_plane_in_place(view):
    cam = view.camera
    cam.off_axis(*SCREEN.corners, heads(1)[0])
    center, _, _, normal = SCREEN.frame
    eyes = of.devices.eye_positions(center + 0.7 * normal, tf.quaternion_about_axis(0.4, (0, 1, 0)), ipd=0.064)
    assert np.linalg.norm(eyes["right"] - eyes["left"]) == pytest.approx(0.064)
    pa, pb, pc = (np.asarray(v) for v in SCREEN.corners)
    corner = cam.world_from_room @ np.append(pa + 0.25 * (pb - pa) + 0.75 * (pc - pa), 1)
    images = []
    for side in ("left", "right"):
        clip = cam.projection_matrix_for_eye(eyes[side]) @ cam.view_matrix_for_eye(eyes[side]) @ corner
        images.append(clip[:2] / clip[3])
        np.testing.assert_allclose(images[-1], [-0.5, 0.5], atol=1e-9)
    off = np.append(pa + 0.5 * (pb - pa) + 0.5 * (pc - pa) - 0.3 * np.asarray(normal), 1)   # behind the screen
    par = [(cam.projection_matrix_for_eye(eyes[s]) @ cam.view_matrix_for_eye(eyes[s]) @ (cam.world_from_room @ off))
           for s in ("left", "right")]
    assert abs(par[0][0] / par[0][3] - par[1][0] / par[1][3]) > 1e-3   # parallax off the screen plane


def test_tracked_stereo_renders_each_eye_from_its_place_on_the_head(view, tmp_path):
    """Stereo under head tracking: each eye's matrices (the ones a stereo snapshot renders
    with) are Kooima's formula at that eye, ipd apart along the turned and rolled head's x axis."""
    center, right, up, normal = SCREEN.frame
    positions = [center + normal * d + right * x for d, x in ((0.5, -0.2), (0.7, 0.1), (0.9, 0.3))]
    quats = [tf.quaternion_from_euler(yaw, 0.0, roll, "syxz") for yaw, roll in ((0.5, 0.0), (-0.3, 0.4), (0.1, -0.6))]
    path = of.devices.write_recording(tmp_path / "head.jsonl", pose_stream(positions, quats), device="tracker")
    action = of.devices.HeadTracking(screen=SCREEN, ipd=0.07)
    m = of.devices.Mapping()
    m.bind(action, device="tracker", id=0)
    m.attach(view)
    cam = view.camera
    checked = []

    def check(e):
        eyes = of.devices.eye_positions(e.position, e.orientation, ipd=0.07)
        for side in ("left", "right"):
            P = cam.stereo_projection_matrix(side)
            n, f = P[2, 3] / (P[2, 2] - 1), P[2, 3] / (P[2, 2] + 1)
            room = P @ cam.stereo_view_matrix(side) @ cam.world_from_room
            np.testing.assert_allclose(room, kooima(*SCREEN.corners, eyes[side], n, f), rtol=1e-9, atol=1e-9)
        checked.append(e.time)

    of.devices.subscribe(view.scene, check)   # after the mapping's subscription: the camera has moved
    with of.devices.ReplayDevice(str(path), speed=0).attach(view.scene) as dev:
        assert dev.wait_finished(10)
    view.scene.process_events()
    assert len(checked) == 3 and cam.eye_separation == pytest.approx(0.07)
    view.stereo = "side_by_side"
    assert view.snapshot().shape[:2] == (H, W)
    with pytest.raises(ValueError, match="no direction"):
        cam.set_tracked_eye(positions[0], eye_axis=(0, 0, 0))
    m.detach()


def bvh_root_channels(path, frames):
    """The root's 6 channels (X/Y/Zposition, then rotations in file order) of the first frames."""
    text = path.read_text()
    head, motion = text.split("MOTION", 1)
    root = head.split("CHANNELS", 1)[1].split("\n", 1)[0].split()
    lines = motion.strip().splitlines()
    dt = float(lines[1].split(":")[1])
    rows = np.array([[float(v) for v in line.split()[:6]] for line in lines[2:2 + frames]])
    return root[1:7], dt, rows


def test_an_object_follows_a_recorded_marker(tmp_path, data_dir):
    names, dt, rows = bvh_root_channels(data_dir / "animation" / "01_01.bvh", 240)
    assert names[:3] == ["Xposition", "Yposition", "Zposition"]
    axes = "r" + "".join(n[0].lower() for n in names[3:])    # rotating frame, in the file's order (e.g. 'rzyx')
    mats = [tf.euler_matrix(*np.radians(r[3:]), axes=axes) for r in rows]
    for m_, r in zip(mats, rows):
        m_[:3, 3] = r[:3] * 0.0254                            # CMU: inches -> meters
    events = [(i * dt, of.devices.DeviceEvent("pose", i * dt, "mocap", 0, position=tuple(m_[:3, 3]),
                                              orientation=tuple(tf.quaternion_from_matrix(m_))))
              for i, m_ in enumerate(mats)]
    path = of.devices.write_recording(tmp_path / "hips.jsonl", events, device="mocap")
    scene = of.Scene()
    mesh = scene.add(of.TriangleMesh.from_arrays(np.eye(3), np.array([[0, 1, 2]])))
    mesh.name = "prop"
    view = scene.view(64, 64)
    room_to_world = tf.scale_matrix(2.0) @ tf.translation_matrix((0, -1, 0))
    m = of.devices.Mapping()
    m.bind(of.devices.MarkerAttach("prop", relative=False, room_to_world=room_to_world.tolist()), device="mocap")
    m.attach(view)
    got = []
    of.devices.subscribe(scene, lambda e: got.append(np.array(mesh.transform)))
    log_before = len(scene.script_log())
    with of.devices.ReplayDevice(str(path), speed=8.0).attach(scene) as dev:   # 2 s of capture in 0.25 s
        while not dev.wait_finished(0.01):
            scene.process_events()
    scene.process_events()
    assert len(got) == 240
    for g, m_ in zip(got, mats):
        np.testing.assert_allclose(g, room_to_world @ m_, atol=1e-9)
    assert len(scene.script_log()) == log_before          # not logged per pose ...
    m.detach()
    assert scene.script_log()[-1].startswith(f"scene.object({mesh.id}).transform = ")   # ... but once at the end
    again = of.Scene()
    ids = again.replay(scene.script_log())
    assert np.array_equal(again.object(ids[mesh.id]).transform, mesh.transform)   # the log replays the last pose

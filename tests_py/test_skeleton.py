"""Skeletons and skeletal animation against independent references.

Forward kinematics is checked against a plain numpy implementation written
here from the BVH text (its own little parser, not ours), rotation orders
and slerp against scipy's Rotation, skinning against numpy LBS, volumes
against trimesh.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation, Slerp

import openflipper as of

ANIMATION = Path(__file__).resolve().parents[2] / "shared" / "data" / "animation"
# Boxing_Toes.bvh says "Frames: 3069" over 3070 frame lines: the reader keeps them all (and warns).
FILES = {"01_01.bvh": (31, 96, 2752), "Boxing_Toes.bvh": (21, 66, 3070), "test_mocapbank.bvh": (19, 60, 455)}


# -- an independent reading of the BVH text ------------------------------------------------------
def parse_bvh_text(text: str):
    """(names, parents, offsets, channels per joint, frame_time, motion rows) from BVH text."""
    head, motion = re.split(r"^\s*MOTION\s*$", text, flags=re.M)
    tokens = head.split()
    names, parents, offsets, channels, stack = [], [], [], [], []
    i = 1  # after HIERARCHY
    while i < len(tokens):
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            names.append(tokens[i + 1])
            parents.append(stack[-1] if stack else -1)
            offsets.append([0.0, 0.0, 0.0])
            channels.append([])
            stack.append(len(names) - 1)
            i += 3  # name, "{"
        elif t == "End":
            depth = 0
            while True:  # skip the End Site block
                i += 1
                depth += tokens[i] == "{"
                depth -= tokens[i] == "}"
                if depth == 0 and tokens[i] == "}":
                    break
            i += 1
        elif t == "OFFSET":
            offsets[stack[-1]] = [float(x) for x in tokens[i + 1:i + 4]]
            i += 4
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            channels[stack[-1]] = tokens[i + 2:i + 2 + n]
            i += 2 + n
        elif t == "}":
            stack.pop()
            i += 1
        else:
            raise AssertionError(f"unexpected {t!r}")
    lines = [ln for ln in motion.strip().splitlines() if ln.strip()]
    frame_time = float(lines[1].split(":")[1])
    rows = np.array([[float(x) for x in ln.split()] for ln in lines[2:]])
    return names, np.array(parents), np.array(offsets), channels, frame_time, rows


def axis_rotation(axis: str, degrees: float) -> np.ndarray:
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    return {"X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def reference_pose(parents, offsets, channels, row) -> np.ndarray:
    """World 4x4 transforms of one frame, joint by joint, channel by channel."""
    world, col = [], 0
    for j, chans in enumerate(channels):
        t = offsets[j].astype(float).copy()
        r = np.eye(3)
        for name in chans:
            v = row[col]
            col += 1
            if name.endswith("position"):
                t["XYZ".index(name[0])] += v
            else:
                r = r @ axis_rotation(name[0], v)
        local = np.eye(4)
        local[:3, :3], local[:3, 3] = r, t
        world.append(local if parents[j] < 0 else world[parents[j]] @ local)
    return np.array(world)


def one_joint_bvh(order: str, angles, position=(0.0, 0.0, 0.0)) -> str:
    chans = " ".join(f"{a}rotation" for a in order)
    row = " ".join(str(x) for x in (*position, *angles))
    return ("HIERARCHY\nROOT j\n{\n\tOFFSET 0.25 -0.5 1\n\tCHANNELS 6 Xposition Yposition Zposition " + chans +
            "\n\tEnd Site\n\t{\n\t\tOFFSET 0 1 0\n\t}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n" + row + "\n")


@pytest.fixture
def scene():
    return of.Scene()


# -- files and forward kinematics ----------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(FILES))
def test_forward_kinematics_matches_numpy_from_the_text(scene, name):
    path = ANIMATION / name
    names, parents, offsets, channels, frame_time, rows = parse_bvh_text(path.read_text())
    skel = scene.load(path)
    joints, n_channels, frames = FILES[name]
    assert isinstance(skel, of.Skeleton)
    assert skel.joint_names == names and skel.n_joints == joints
    np.testing.assert_array_equal(skel.parents, parents)
    np.testing.assert_array_equal(skel.rest_offsets, offsets)
    assert [list(c) for c in skel.joint_channels] == channels
    anim = skel.animations["take"]
    assert anim.frames.shape == (frames, n_channels) == rows.shape
    np.testing.assert_array_equal(anim.frames, rows)  # both read the decimal text correctly rounded
    assert anim.frame_time == frame_time
    every = anim.transforms
    assert every.shape == (frames, joints, 4, 4) and not every.flags.writeable
    for f in sorted({0, 1, frames - 1, *range(0, frames, max(1, frames // 60))}):
        ref = reference_pose(parents, offsets, channels, rows[f])
        np.testing.assert_allclose(every[f], ref, rtol=0, atol=1e-9, err_msg=f"{name} frame {f}")
        np.testing.assert_allclose(skel.pose(frame=f), ref, rtol=0, atol=1e-9)
    np.testing.assert_allclose(skel.rest_pose()[:, :3, 3], reference_pose(parents, offsets, [[]] * joints, [])[:, :3, 3], atol=1e-12)


@pytest.mark.parametrize("order", ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"])
def test_every_rotation_order_on_a_one_joint_file(scene, tmp_path, order):
    angles = (37.5, -62.25, 121.0)
    path = tmp_path / f"one_{order}.bvh"
    path.write_text(one_joint_bvh(order, angles, (1.0, 2.0, 3.0)))
    skel = scene.load(path)
    assert skel.rotation_orders == [order]
    T = skel.pose(frame=0)[0]
    # scipy's upper-case sequences are intrinsic: R = R_first R_second R_third, as BVH means it.
    np.testing.assert_allclose(T[:3, :3], Rotation.from_euler(order, angles, degrees=True).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(T[:3, 3], [1.25, 1.5, 4.0], atol=1e-12)
    rest_box = skel.bounding_box()  # the rest pose is shown: the joint at its offset, the end site above
    np.testing.assert_allclose(rest_box, ([0.25, -0.5, 1], [0.25, 0.5, 1]), atol=1e-12)
    scene.animation.set_frame(skel, 0)
    lo, hi = skel.bounding_box()
    end = T[:3, :3] @ [0, 1, 0] + T[:3, 3]
    for p in (T[:3, 3], end):  # the box holds the joint and its end site
        assert np.all(np.asarray(lo) <= p + 1e-12) and np.all(p <= np.asarray(hi) + 1e-12)


def test_bvh_round_trip_is_exact(scene, tmp_path):
    for name in FILES:
        skel = scene.load(ANIMATION / name)
        out = tmp_path / name
        scene.save(skel, out)
        again = scene.load(out)
        assert again.joint_names == skel.joint_names
        assert again.joint_channels == skel.joint_channels
        np.testing.assert_array_equal(again.rest_offsets, skel.rest_offsets)
        np.testing.assert_array_equal(again.end_sites, skel.end_sites)
        np.testing.assert_array_equal(again.animations["take"].frames, skel.animations["take"].frames)
        assert again.animations["take"].frame_time == skel.animations["take"].frame_time
        # ... and every number written is the file's own to its printed precision.
        _, _, offsets, _, frame_time, rows = parse_bvh_text(out.read_text())
        np.testing.assert_array_equal(rows, parse_bvh_text((ANIMATION / name).read_text())[5])
        assert frame_time == skel.animations["take"].frame_time


@pytest.mark.parametrize("edit, expect", [
    (("  }\n}\n", "  }\n"), "line 15: MOTION inside joint 'Hips'"),
    (("}\nMOTION", "}\n}\nMOTION"), "line 16: '}' without a matching '{'"),
    (("CHANNELS 3 Zrotation", "CHANNELS 3 Qrotation"), "line 9: unknown channel name 'Qrotation'"),
    (("CHANNELS 3", "CHANNELS 2"), "line 9: more channel names than 'CHANNELS 2' says ('Yrotation')"),
    (("0.5 0.6 0.7 0.8", "0.5 0.6 0.7"), "line 20: frame 1 has 8 values, the hierarchy has 9 channels"),
    (("Frame Time: 0.05", "Frame Time: -0.05"), "line 18: negative frame time"),
])
def test_malformed_bvh_names_the_line(scene, tmp_path, edit, expect):
    text = ("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
            "  JOINT Chest\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n"
            "      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.05\n1 2 3 4 5 6 7 8 9\n"
            "0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9\n")
    path = tmp_path / "bad.bvh"
    path.write_text(text.replace(*edit, 1))
    with pytest.raises(of.FileFormatError, match=re.escape(expect)) as err:
        scene.load(path)
    assert "bad.bvh" in str(err.value)


# -- interpolation and playback -------------------------------------------------------------------
def local_rotations_and_translations(skel, row):
    """Per joint: the rotation (scipy) and translation of its local transform, from the channels."""
    rots, trans = [], []
    offs = skel.channel_offsets
    for j, chans in enumerate(skel.joint_channels):
        vals = row[offs[j]:offs[j + 1]]
        order = "".join(c[0] for c in chans if c.endswith("rotation"))
        angles = [v for c, v in zip(chans, vals) if c.endswith("rotation")]
        t = skel.rest_offsets[j].copy()
        for c, v in zip(chans, vals):
            if c.endswith("position"):
                t["XYZ".index(c[0])] += v
        rots.append(Rotation.from_euler(order, angles, degrees=True) if order else Rotation.identity())
        trans.append(t)
    return rots, np.array(trans)


def slerp_pose(skel, row0, row1, alpha):
    r0, t0 = local_rotations_and_translations(skel, row0)
    r1, t1 = local_rotations_and_translations(skel, row1)
    world = []
    for j in range(skel.n_joints):
        r = Slerp([0, 1], Rotation.concatenate([r0[j], r1[j]]))([alpha])[0]
        local = np.eye(4)
        local[:3, :3], local[:3, 3] = r.as_matrix(), (1 - alpha) * t0[j] + alpha * t1[j]
        p = skel.parents[j]
        world.append(local if p < 0 else world[p] @ local)
    return np.array(world)


def test_interpolated_frames_equal_slerp(scene):
    skel = scene.load(ANIMATION / "test_mocapbank.bvh")
    rows = skel.animations["take"].frames
    for f, alpha in [(10, 0.5), (200, 0.25), (453, 0.9)]:
        ref = slerp_pose(skel, rows[f], rows[f + 1], alpha)
        np.testing.assert_allclose(skel.pose(frame=f + alpha), ref, rtol=0, atol=1e-9)
    # Playback at 4x the file's rate lands between frames; each sample is that slerp.
    pb = scene.animation.play(skel, "take", fps=120.0)
    times = []
    for t in pb.frames():
        times.append(t)
        if len(times) == 7:
            break
    f = 6 * (1 / 120) / skel.animations["take"].frame_time
    np.testing.assert_allclose(skel.pose(), slerp_pose(skel, rows[int(f)], rows[int(f) + 1], f - int(f)), atol=1e-9)
    np.testing.assert_allclose(times, np.arange(7) / 120.0)
    pb.stop()


def test_playback_logs_once_and_undoes_to_the_pose_before(scene):
    skel = scene.load(ANIMATION / "test_mocapbank.bvh")
    scene.animation.set_frame(skel, 3)
    lines = len(scene.script_log())
    pb = scene.animation.play(skel)  # at the file's own rate: every frame once
    samples = list(pb.frames())
    assert len(samples) == 455 and not pb.playing and skel.frame == 454
    log = scene.script_log()[lines:]
    assert len(log) == 1 and "skeleton.set_frame" in log[0] and "frame=454" in log[0]
    scene.undo(skel)
    assert skel.frame == 3
    # The log replays to the same pose.
    other = of.Scene()
    other.replay(scene.script_log())
    np.testing.assert_array_equal(other.object(skel.id).pose(), skel.pose())


def test_tick_follows_the_wall_clock_and_pause_resume(scene):
    skel = scene.load(ANIMATION / "test_mocapbank.bvh")
    ft = skel.animations["take"].frame_time
    pb = scene.animation.play(skel, fps=30, speed=2.0)
    pb.tick(now=100.0)               # the clock starts here
    assert skel.frame == 0
    scene.animation.tick(now=100.5)  # 15 samples of 2/30 s
    assert pb.time == pytest.approx(1.0) and skel.frame == pytest.approx(1.0 / ft)
    scene.animation.pause(skel)
    assert not scene.animation.playing(skel)
    pb.tick(now=200.0)
    assert pb.time == pytest.approx(1.0)
    scene.animation.resume(skel)
    pb.tick(now=300.0)
    pb.tick(now=300.1)               # 3 more samples
    assert pb.time == pytest.approx(1.2) and skel.frame == pytest.approx(1.2 / ft)
    pb.tick(now=400.0)               # past the end: stops at the last frame
    assert skel.frame == 454 and not pb.playing
    loop = scene.animation.play(skel, loop=True)
    loop.seek(15.0)
    loop.tick(now=0.0)
    loop.tick(now=0.2)               # 6 samples of one frame past 15 s wraps past the span
    assert skel.frame == pytest.approx(((15.0 + 6 * ft) % (454 * ft)) / ft, abs=1e-6)
    scene.animation.stop(skel)


# -- skinning ------------------------------------------------------------------------------------
def chain_skeleton(n_bones=2, length=1.0):
    names = [f"j{i}" for i in range(n_bones)]
    parents = np.arange(n_bones) - 1
    offsets = np.zeros((n_bones, 3))
    offsets[1:, 1] = length
    ends = np.full((n_bones, 3), np.nan)
    ends[-1] = (0, length, 0)
    return of.Skeleton.from_joints(names, parents, offsets, end_sites=ends)


def numpy_lbs(rest, joints, weights, pose, bind):
    skin = pose @ np.linalg.inv(bind)                         # (J, 4, 4)
    m = np.einsum("vk,vkij->vij", weights, skin[joints])      # (n, 4, 4)
    return np.einsum("vij,vj->vi", m[:, :3, :3], rest) + m[:, :3, 3]


def test_lbs_matches_numpy_on_a_small_mesh(scene):
    skel = scene.add(chain_skeleton(3))
    frames = np.zeros((2, skel.n_channels))
    frames[1, :6] = (0.5, -0.25, 0.1, 30, -20, 10)
    frames[1, 6:9] = (45, 10, -5)
    frames[1, 9:12] = (-60, 25, 15)
    scene.plugins.skeleton.add_animation(skel, "wave", frames, frame_time=0.1)
    pts = np.array([[0.1, 0.2, 0], [0.1, 0.9, 0.1], [-0.1, 1.1, 0], [0.2, 1.8, -0.1], [0, 2.5, 0.2], [0.3, 1.5, 0.3]])
    mesh = scene.add(of.TriangleMesh.from_arrays(pts, np.array([[0, 1, 5], [1, 2, 5], [2, 3, 5], [3, 4, 5]])))
    joints = np.array([[0, 1], [0, 1], [1, 0], [1, 2], [2, 1], [1, 2]])
    weights = np.array([[1.0, 0.0], [0.6, 0.4], [0.7, 0.3], [0.5, 0.5], [0.9, 0.1], [0.2, 0.8]])
    scene.plugins.skeleton.attach(mesh, skel, weights=weights, joints=joints)
    bind = skel.pose()
    scene.animation.set_frame(skel, 1, animation="wave")
    expected = numpy_lbs(pts, joints, weights, skel.pose(), bind)
    np.testing.assert_allclose(mesh.points, expected, rtol=0, atol=1e-12)
    j, w = skel.skin_weights(mesh)
    order = np.argsort(-weights, axis=1, kind="stable")
    np.testing.assert_array_equal(w, np.take_along_axis(weights, order, 1))
    # The pure kernel gives the same, and dense weights mean the same.
    np.testing.assert_allclose(skel.skin(pts, joints, weights, frame=1, animation="wave"), expected, atol=1e-12)
    dense = np.zeros((6, 3))
    np.put_along_axis(dense, joints, weights, 1)
    scene.plugins.skeleton.attach(mesh, skel, weights=dense * 3.0)  # rows are normalized; bound at frame 1
    scene.animation.set_frame(skel, 0)
    np.testing.assert_allclose(mesh.points, numpy_lbs(expected, joints, weights, skel.pose(), skel.pose(frame=1)), atol=1e-12)
    # Undoing the pose moves the mesh back.
    scene.undo(skel)
    np.testing.assert_allclose(mesh.points, expected, atol=1e-12)
    # The log (the skeleton added through its type's encoding, the weights, the poses) replays exactly.
    other = of.Scene()
    other.replay(scene.script_log())
    np.testing.assert_array_equal(other.object(mesh.id).points, mesh.points)
    assert other.object(skel.id).joint_names == skel.joint_names


def test_undo_and_redo_of_attach_and_detach_are_bit_for_bit(scene):
    """Issue 18: at the bind pose the mesh is where it was bound, exactly: undo and redo of attach/detach re-pose
    the bound mesh, and the linear blend's rounding (1 ulp in points and normals) must not show there."""
    skel = scene.add(chain_skeleton(3))
    frames = np.zeros((1, skel.n_channels))
    frames[0, 3:12] = (30, -20, 10, 45, 10, -5, -60, 25, 15)
    scene.plugins.skeleton.add_animation(skel, "bent", frames, frame_time=0.1)
    scene.animation.set_frame(skel, 0, animation="bent")  # bound away from the rest pose
    rng = np.random.default_rng(5)
    mesh = scene.add(of.TriangleMesh.from_arrays(rng.random((40, 3)) * (1, 2.5, 1), rng.integers(0, 40, (30, 3))))

    def arrays():
        return [np.array(a).tobytes() for a in (mesh.points, mesh.vertex_normals, mesh.face_normals)]

    unbound = arrays()
    scene.plugins.skeleton.attach(mesh, skel, method="linear")
    bound = arrays()
    assert bound == unbound  # attach keeps the points
    scene.undo(skel)
    assert arrays() == unbound
    scene.redo(skel)
    assert arrays() == bound
    scene.plugins.skeleton.detach(mesh, skel)
    scene.undo(skel)
    assert arrays() == bound


def capped_cylinder(radius=0.25, length=2.0, rings=81, segments=48):
    """A closed cylinder along y from 0 to length (rings of vertices, fan caps)."""
    ys = np.linspace(0, length, rings)
    a = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    ring = np.stack([radius * np.cos(a), np.zeros_like(a), -radius * np.sin(a)], 1)
    pts = np.concatenate([ring + [0, y, 0] for y in ys] + [[[0, 0, 0]], [[0, length, 0]]])
    faces = []
    for r in range(rings - 1):
        for s in range(segments):
            a0, a1 = r * segments + s, r * segments + (s + 1) % segments
            b0, b1 = a0 + segments, a1 + segments
            faces += [[a0, a1, b1], [a0, b1, b0]]
    bottom, top = len(pts) - 2, len(pts) - 1
    for s in range(segments):
        faces.append([bottom, (s + 1) % segments, s])
        faces.append([top, (rings - 1) * segments + s, (rings - 1) * segments + (s + 1) % segments])
    return pts, np.array(faces)


def cylinder_volumes(scene, method, angles):
    """Volume after posing a 2-bone cylinder: joint 1 (at mid-length) turned by angles (Z, X, Y) degrees."""
    skel = scene.add(chain_skeleton(2))
    frames = np.zeros((1, skel.n_channels))
    frames[0, 6:9] = angles
    scene.plugins.skeleton.add_animation(skel, "bend", frames)
    pts, faces = capped_cylinder()
    mesh = scene.add(of.TriangleMesh.from_arrays(pts, faces))
    v0 = trimesh.Trimesh(pts, faces, process=False).volume
    scene.plugins.skeleton.attach(mesh, skel, method=method)
    scene.animation.set_frame(skel, 0, animation="bend")
    return v0, trimesh.Trimesh(np.array(mesh.points), faces, process=False).volume


# Measured on this mesh (2 bones, computed weights, falloff 1): bent 90 degrees DQS keeps 99.98 % of
# the volume, LBS 86.8 %; twisted 150 degrees DQS 99.9 %, LBS 50.7 % (the candy wrapper).
def test_bent_cylinder_keeps_its_volume_with_dual_quaternions(scene):
    v0, dqs = cylinder_volumes(scene, "dual_quaternion", (90, 0, 0))
    _, lbs = cylinder_volumes(scene, "linear", (90, 0, 0))
    assert v0 == pytest.approx(np.pi * 0.25 ** 2 * 2.0, rel=0.01)
    assert abs(dqs / v0 - 1) < 0.005         # stated bound: within 0.5 %
    assert lbs / v0 < 0.9                    # LBS collapses the elbow: over 10 % lost


def test_twisted_cylinder_shows_the_candy_wrapper_with_lbs(scene):
    v0, dqs = cylinder_volumes(scene, "dual_quaternion", (0, 0, 150))  # Yrotation: about the bone
    _, lbs = cylinder_volumes(scene, "linear", (0, 0, 150))
    assert abs(dqs / v0 - 1) < 0.005
    assert lbs / v0 < 0.6                    # the middle pinches to a thin neck


def test_computed_weights_follow_the_bones(scene):
    skel = scene.add(chain_skeleton(2))
    pts, faces = capped_cylinder(rings=21)
    mesh = scene.add(of.TriangleMesh.from_arrays(pts, faces))
    scene.plugins.skeleton.attach(mesh, skel, influences=2)
    joints, weights = skel.skin_weights(mesh)
    np.testing.assert_allclose(weights.sum(1), 1.0, atol=1e-12)
    y = pts[:, 1]
    low, high, mid = y < 0.2, y > 1.8, np.abs(y - 1.0) < 1e-9
    assert np.all(joints[low, 0] == 0) and np.all(weights[low, 0] > 0.99)
    assert np.all(joints[high, 0] == 1) and np.all(weights[high, 0] > 0.99)
    np.testing.assert_allclose(weights[mid & (np.abs(pts[:, 0]) > 0.1)], 0.5, atol=1e-9)
    with pytest.raises(ValueError, match="vertex 0 has no weight"):
        scene.plugins.skeleton.attach(mesh, skel, weights=np.zeros((len(pts), 2)))
    with pytest.raises(ValueError, match=r"must have shape \(1010, 2\)"):
        scene.plugins.skeleton.attach(mesh, skel, weights=np.ones((3, 2)))


# -- retargeting, views, logging ----------------------------------------------------------------
def test_retarget_onto_renamed_skeleton_with_other_rotation_orders(scene, tmp_path):
    src_path = ANIMATION / "01_01.bvh"
    text = src_path.read_text()
    text = text.replace("Zrotation Yrotation Xrotation", "Yrotation Xrotation Zrotation")
    text = re.sub(r"(ROOT|JOINT) (\w+)", lambda m: f"{m.group(1)} t_{m.group(2)}", text)
    text = re.sub(r"OFFSET ([-\d.]+) ([-\d.]+) ([-\d.]+)",
                  lambda m: "OFFSET " + " ".join(str(2 * float(g)) for g in m.groups()), text)
    (tmp_path / "target.bvh").write_text(text)
    src = scene.load(src_path)
    dst = scene.load(tmp_path / "target.bvh")
    mapping = {n: "t_" + n for n in src.joint_names}
    scene.plugins.skeleton.retarget(src, dst, joint_map=mapping, result_name="walk")
    assert "walk" in dst.animations and dst.animations["walk"].n_frames == 2752
    for f in (0, 500, 2751):
        a, b = src.pose(frame=f), dst.pose(frame=f, animation="walk")
        np.testing.assert_allclose(b[:, :3, :3], a[:, :3, :3], atol=1e-9)
        np.testing.assert_allclose(b[:, :3, 3], 2 * a[:, :3, 3], atol=1e-8)  # twice the size, twice the steps
    with pytest.raises(ValueError, match="maps to 'Hips', which the target has not"):
        scene.plugins.skeleton.retarget(src, dst)


def test_views_updates_and_errors(scene):
    skel = scene.load(ANIMATION / "test_mocapbank.bvh")
    assert skel.info()["joints"] == 19 and skel.info()["frames"] == 455 and skel.info()["rotation_orders"] == "ZXY"
    frames = skel.animations["take"].frames
    before = skel.animations["take"].transforms[7].copy()
    frames[7, 1] += 10.0                 # Yposition of the root
    skel.update(of.Update.GEOMETRY)
    after = skel.animations["take"].transforms[7]
    np.testing.assert_allclose(after[:, 1, 3] - before[:, 1, 3], 10.0, atol=1e-9)
    skel.rest_offsets[1, 1] += 1.0
    skel.update(of.Update.GEOMETRY)
    assert skel.rest_pose()[1, 1, 3] == pytest.approx(10.2870 + 1.0)
    assert skel.animation is None and skel.pose().shape == (19, 4, 4)
    with pytest.raises(KeyError, match="'walk'.*has: 'take'"):
        skel.animations["walk"]
    with pytest.raises(IndexError, match="outside animation 'take'"):
        skel.pose(frame=455)
    with pytest.raises(ValueError, match="is below its minimum"):
        scene.animation.set_frame(skel, -1)
    with pytest.raises(ValueError, match="outside animation 'take'"):
        scene.animation.set_frame(skel, 454.5)
    scene.remove(skel)
    with pytest.raises(of.ObjectDeletedError):
        frames = skel.animations
    del frames  # views taken before stay readable


def test_set_frame_is_logged_and_replays(scene):
    skel = scene.load(ANIMATION / "01_01.bvh")
    scene.animation.set_frame(skel, 100)
    scene.animation.set_frame(skel, 250.5)
    T = skel.pose(frame=100)
    assert skel.frame == 250.5 and skel.animation == "take"
    assert sum("skeleton.set_frame" in line for line in scene.script_log()) == 2
    other = of.Scene()
    other.replay(scene.script_log())
    np.testing.assert_array_equal(other.object(skel.id).pose(), skel.pose())
    scene.undo(skel)
    np.testing.assert_array_equal(skel.pose(), T)

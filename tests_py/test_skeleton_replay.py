"""A session with skeletons replays bit for bit from the recorder's commands, their JSON and the
script log's lines: loads and adds (the skeleton's encode/decode hooks), the plug-in's functions
(set_frame, attach, retarget, add_animation), writes through the skeleton's numpy views, playback
logged where it stops, undo and redo."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import openflipper as of

ANIMATION = Path(__file__).resolve().parents[2] / "shared" / "data" / "animation"


def chain(n=3):
    offsets = np.zeros((n, 3))
    offsets[1:, 1] = 1.0
    ends = np.full((n, 3), np.nan)
    ends[-1] = (0, 1, 0)
    return of.Skeleton.from_joints([f"j{i}" for i in range(n)], np.arange(n) - 1, offsets, end_sites=ends)


def skeleton_state(s: of.Skeleton, ids: dict) -> dict:
    d = {"names": s.joint_names, "parents": s.parents.tobytes(), "rest": s.rest_offsets.tobytes(),
         "ends": s.end_sites.tobytes(), "channels": s.joint_channels, "animation": s.animation, "frame": s.frame,
         "pose": s.pose().tobytes(), "bound": [ids[m] for m in s.bound_meshes]}
    for name in s.animations:
        a = s.animations[name]
        d["anim/" + name] = (a.frame_time, a.frames.tobytes())
    return d


def state(scene: of.Scene) -> list:
    """Every object's data as bytes, in scene order, objects by their position (not their ids)."""
    ids = {o.id: i for i, o in enumerate(scene.objects)}
    out = []
    for o in scene.objects:
        d = {"type": o.type_name, "name": o.name}
        if isinstance(o, of.Skeleton):
            d.update(skeleton_state(o, ids))
            for m in o.bound_meshes:
                j, w = o.skin_weights(scene.object(m))
                d[f"weights/{ids[m]}"] = (j.tobytes(), w.tobytes())
        elif isinstance(o, of.TriangleMesh):
            d.update(points=o.points.tobytes(), normals=o.vertex_normals.tobytes(), faces=o.face_indices.tobytes())
        out.append(d)
    return out


@pytest.fixture(scope="module")
def session():
    s = of.Scene()
    walk = s.load(ANIMATION / "01_01.bvh")
    arm = s.add(chain(3))
    frames = np.zeros((3, arm.n_channels))
    frames[1, 3:6] = (30.0, -20.0, 10.0 / 3.0)
    frames[2, 6:12] = (45.0, 10.0, -5.0, -60.0, 25.0, 1.0 / 7.0)
    s.plugins.skeleton.add_animation(arm, "wave", frames, frame_time=0.1)
    rng = np.random.default_rng(7)
    x, y = np.meshgrid(np.linspace(-0.3, 0.3, 6), np.linspace(0, 2.4, 13))
    pts = np.c_[x.ravel(), y.ravel(), 0.1 * rng.random(x.size)]
    i = np.arange(x.size).reshape(x.shape)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel()
    mesh = s.add(of.TriangleMesh.from_arrays(pts, np.r_[np.c_[a, b, d], np.c_[a, d, c]]))
    s.plugins.skeleton.attach(mesh, arm, method="dual_quaternion")          # computed weights
    s.animation.set_frame(arm, 1.5, animation="wave")                        # fractional: slerp
    arm.animations["wave"].frames[2, 4] = 12.5 / 3.0                          # a write through a view
    arm.update(of.Update.GEOMETRY)
    arm.rest_offsets[2, 0] = 0.125                                            # not announced: recorded anyway
    s.animation.set_frame(arm, 2)
    body = s.add(of.TriangleMesh.from_arrays(pts + (1, 0, 0), np.r_[np.c_[a, b, d], np.c_[a, d, c]]))
    s.plugins.skeleton.attach(body, walk)                                    # 31 joints, computed weights
    s.animation.set_frame(walk, 100)
    other = s.load(ANIMATION / "01_01.bvh")
    s.plugins.skeleton.retarget(walk, other, result_name="walk")
    pb = s.animation.play(other, "walk", fps=90.0)                           # between frames; logged once, at the stop
    for n, _ in enumerate(pb.frames()):
        if n == 40:
            break
    pb.stop()
    s.animation.set_time(walk, 3.3)
    s.undo(walk)
    s.redo(walk)
    s.plugins.skeleton.detach(body, walk)
    s.animation.set_frame(walk, 7)
    return s


def test_a_skeleton_session_replays_bit_for_bit(session):
    commands = session.commands()
    ops = [c.op for c in commands]
    assert ops.count("write") == 2 and ops.count("add") == 3 and ops.count("load") == 2
    labels = [c.label for c in commands]
    for fn in ("set_frame", "set_time", "attach", "detach", "retarget", "add_animation"):
        assert f"skeleton.{fn}" in labels, fn
    assert labels.count("skeleton.set_frame") == 5  # the playback's stop is one of them
    expected = state(session)
    for source in (commands, json.loads(json.dumps([c.to_json() for c in commands])), session.script_log()):
        replayed = of.Scene()
        replayed.replay(source)
        assert state(replayed) == expected
    replayed = of.Scene()
    replayed.replay(session.script_log())
    assert replayed.script_log() == session.script_log()  # the replay records the same commands


def test_a_replayed_skeleton_keeps_its_undo_history(session):
    replayed = of.Scene()
    mapping = replayed.replay(session.commands())
    walk = session.objects[0]
    again = replayed.object(mapping[walk.id])
    assert again.frame == walk.frame == 7
    replayed.undo(again)  # back to set_time(3.3), redone before the detach
    assert again.frame == pytest.approx(3.3 / walk.animations["take"].frame_time, abs=1e-12)

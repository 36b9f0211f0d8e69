"""Playback of a skinned mesh: drawn as any mesh, an update like any other, recorded once.

A two-bone cylinder skinned to a chain skeleton plays a bend. Each sample shown must draw exactly
as a plain TriangleMesh holding the same points draws in another scene, with points equal to a
numpy LBS of the pose, and only positions and normals go to the GPU. The recorder
(scene.commands(), CommandRecorded events) must see one command per script call and none per
frame of playback, while every frame announces Geometry on the skeleton and the mesh.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_skeleton import capped_cylinder, chain_skeleton, numpy_lbs

FRAMES = 9


def bend_frames(skel):
    frames = np.zeros((FRAMES, skel.n_channels))
    frames[:, 6] = np.linspace(0, 80, FRAMES)   # joint 1 about Z
    frames[:, 7] = np.linspace(0, -30, FRAMES)  # and X
    frames[:, 0] = np.linspace(0, 0.4, FRAMES)  # the root slides along x
    return frames


@pytest.fixture
def rig(scene):
    skel = scene.add(chain_skeleton(2))
    scene.plugins.skeleton.add_animation(skel, "bend", bend_frames(skel), frame_time=0.1)
    pts, faces = capped_cylinder(rings=21, segments=24)
    mesh = scene.add(of.TriangleMesh.from_arrays(pts, faces))
    scene.plugins.skeleton.attach(mesh, skel)
    return scene, skel, mesh, pts, faces


def camera(view):
    view.camera.look_at((0.8, 1.0, 4.0), (0.3, 1.0, 0.0), (0, 1, 0))
    view.camera.set_near_far(0.5, 10.0)
    return view


def plain_mesh_image(points, faces, draw_mode):
    """The same points as a mesh of its own in a scene of its own, drawn by the same view settings."""
    other = of.Scene()
    other.add(of.TriangleMesh.from_arrays(np.array(points), faces))
    view = camera(other.view(160, 120))
    view.draw_mode = draw_mode
    return view.snapshot()


@pytest.mark.parametrize("draw_mode", ["smooth", "flat+wireframe"])
def test_a_skinned_mesh_playing_draws_as_a_plain_mesh_of_its_points(rig, draw_mode):
    scene, skel, mesh, rest, faces = rig
    skel.visible = False  # the mesh alone
    view = camera(scene.view(160, 120))
    view.draw_mode = draw_mode
    joints, weights = skel.skin_weights(mesh)
    bind = skel.rest_pose()
    images = []
    pb = scene.animation.play(skel, "bend", fps=25)  # 2.5 samples per frame: most fall between frames
    for t in pb.frames():
        np.testing.assert_allclose(mesh.points, numpy_lbs(rest, joints, weights, skel.pose(), bind), rtol=0, atol=1e-9)
        img = view.snapshot()
        np.testing.assert_array_equal(img, plain_mesh_image(mesh.points, faces, draw_mode))
        if t > 0:  # after the first upload, a new pose re-uploads the positions and normals (float32 xyz each), nothing else
            assert of._core.gpu_upload_bytes(mesh) == 2 * 3 * 4 * mesh.n_vertices
        images.append(img)
    assert len(images) == 21 and skel.frame == FRAMES - 1
    assert all(not np.array_equal(a, b) for a, b in zip(images, images[1:]))  # it moves on every sample


def test_playback_records_one_command_where_it_stops_and_updates_every_frame(rig):
    scene, skel, mesh, rest, faces = rig
    held = mesh.points  # a live view: the recorder watches it for writes
    updates, recorded = [], []
    scene.subscribe("ObjectUpdated", lambda e: updates.append((e["id"], e["update"])))
    scene.subscribe("CommandRecorded", lambda e: recorded.append(e["label"]))
    before = len(scene.commands())
    pb = scene.animation.play(skel, "bend", fps=20)
    samples = 0
    for _ in pb.frames():
        samples += 1
        if samples == 5:  # another command in the middle of playback
            scene.plugins.selection.select_elements(skel, "joint", [1])
    commands = scene.commands()[before:]
    assert [(c.op, c.params.get("function")) for c in commands] == [("call", "select_elements"), ("call", "set_frame")]
    assert commands[-1].args["frame"] == FRAMES - 1 and len(recorded) == 2
    geometry = int(of.Update.GEOMETRY)
    for obj in (skel, mesh):  # every sample shown was announced, as any Geometry change is
        assert sum(1 for i, u in updates if i == obj.id and u & geometry) >= samples
    # the log replays to the pose reached, and undo goes back to the pose before playback
    other = of.Scene()
    other.replay(scene.script_log())
    np.testing.assert_array_equal(other.object(mesh.id).points, held)
    scene.undo(skel)
    assert skel.animation is None
    np.testing.assert_allclose(mesh.points, rest, atol=1e-12)


def test_a_script_pose_change_is_one_recorded_update(rig):
    scene, skel, mesh, rest, faces = rig
    updates = []
    scene.subscribe("ObjectUpdated", lambda e: updates.append((e["id"], e["update"])))
    before = len(scene.commands())
    scene.animation.set_frame(skel, 3.5, animation="bend")
    (command,) = scene.commands()[before:]
    assert command.op == "call" and command.params["function"] == "set_frame" and command.args["frame"] == 3.5
    geometry = int(of.Update.GEOMETRY)
    assert {i for i, u in updates if u & geometry} == {skel.id, mesh.id}
    assert "skeleton.set_frame" in scene.script_log()[-1]


def test_seek_and_scrub_while_paused(rig):
    scene, skel, mesh, rest, faces = rig
    pb = scene.animation.play(skel, "bend")
    pb.pause()  # the rest pose became frame 0: one set_frame
    assert scene.commands()[-1].args["frame"] == 0
    pb.pause()  # nothing new
    before = len(scene.commands())
    pb.stop()   # nothing new either: the pose shown is the one recorded
    assert len(scene.commands()) == before
    pb = scene.animation.play(skel, "bend")
    pb.pause()
    assert len(scene.commands()) == before
    for t in np.linspace(0, 0.6, 13):  # dragging a slider: shown, not recorded
        pb.scrub(t)
    assert skel.frame == pytest.approx(6.0) and len(scene.commands()) == before
    pb.commit()  # the slider released: one set_frame, the pose shown
    (command,) = scene.commands()[before:]
    assert command.params["function"] == "set_frame" and command.args["frame"] == pytest.approx(6.0)
    pb.commit()  # nothing new to record
    pb.seek(0.25)  # a script's seek while paused is a recorded pose change
    assert skel.frame == pytest.approx(2.5)
    assert [c.args["frame"] for c in scene.commands()[before:]] == pytest.approx([6.0, 2.5])
    scene.undo(skel)
    assert skel.frame == pytest.approx(6.0)
    pb.resume()
    pb.scrub(0.7)  # playing: goes on from there; recorded where it stops
    pb.stop()
    assert scene.commands()[-1].args["frame"] == pytest.approx(7.0)


def test_a_timeline_toggles_and_scrubs_through_the_scene_animation(rig):
    """What the app's timeline calls: toggle (its button), scrub (its slider), any_playing (its timer)."""
    scene, skel, mesh, rest, faces = rig
    anim = scene.animation
    assert not anim.any_playing()
    before = len(scene.commands())
    for f in (1, 2, 3, 4):  # dragged: shown (the mesh follows), not recorded
        anim.scrub(skel, f)
        assert skel.frame == f and len(scene.commands()) == before
        np.testing.assert_allclose(mesh.points, skel.skin(rest, *skel.skin_weights(mesh), frame=f), atol=1e-12)
    anim.scrub(skel, 4, release=True)  # let go: one set_frame
    assert [c.args["frame"] for c in scene.commands()[before:]] == [4]
    pb = anim.toggle(skel)  # plays on from the frame shown
    assert pb.playing and anim.any_playing() and skel.frame == 4
    pb.tick(now=10.0)
    pb.tick(now=10.0 + 2 * 0.1)  # two frames of 0.1 s later
    assert skel.frame == pytest.approx(6)
    anim.scrub(skel, 2)  # dragged while playing: plays on from there, nothing recorded
    assert pb.playing and skel.frame == 2 and len(scene.commands()) == before + 1
    assert anim.toggle(skel) is pb and not pb.playing and not anim.any_playing()  # paused: recorded
    assert scene.commands()[-1].args["frame"] == 2
    assert anim.toggle(skel) is pb and pb.playing  # resumed
    pb.tick(now=20.0)
    pb.tick(now=30.0)  # past the end: stops on the last frame
    assert not anim.any_playing() and skel.frame == FRAMES - 1
    assert anim.toggle(skel).time == 0  # from the last frame, play starts over
    n = len(scene.commands())
    with pytest.raises(KeyError, match="walk"):
        anim.scrub(skel, 1, animation="walk")
    assert anim.playing(skel) and len(scene.commands()) == n  # the playback going on is left alone
    anim.stop(skel)


def test_undo_after_a_scrubbed_resume_goes_back_to_the_pose_recorded(rig):
    scene, skel, mesh, rest, faces = rig
    pb = scene.animation.play(skel, "bend", start=0.3)
    pb.pause()  # recorded: frame 3
    pb.scrub(0.6)  # shown, not recorded
    pb.resume()
    pb.tick(now=1.0)
    pb.tick(now=1.1)  # one frame on
    pb.pause()  # recorded: frame 7
    assert [c.args["frame"] for c in scene.commands() if c.params.get("function") == "set_frame"] == pytest.approx([3, 7])
    scene.undo(skel)
    assert skel.frame == pytest.approx(3)  # never the unrecorded frame 6
    np.testing.assert_allclose(mesh.points, skel.skin(rest, *skel.skin_weights(mesh), frame=3), atol=1e-12)

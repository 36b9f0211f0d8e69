"""Skeletons in the desktop app (under Xvfb, as test_app.py runs it): the timeline follows the
skeleton selected in the object list, its button plays by the wall clock and pauses, its slider
scrubs, and the recorder sees one set_frame where each stops, never one per frame; a playback a
script starts is animated too; the selection toolbar offers the skeleton's primitives."""
from __future__ import annotations

import pytest

from test_app import display, run_app_script  # noqa: F401  (display: the module's Xvfb fixture)

SCRIPT = r"""

def calls(commands):
    return [(c.op, c.params.get("function"), c.args.get("frame")) for c in commands]


def play_a_while(skel):  # runs the event loop until the wall clock moved the skeleton on (at most 10 s when loaded)
    app.process_events(0.3)
    for _ in range(100):
        if skel.frame > 0:
            break
        app.process_events(0.1)


scene = app.scene
walk, box = scene.objects
tl = app.window.timeline
out["first"] = tl.state
app.test.select_objects([box.id])
app.process_events(0.05)
out["selected"] = tl.state
box.target = True
out["primitives"] = app.window.selection_primitives
view = app.view.viewports[0]
view.camera.view_all()
rest_image = app.window.snapshot_view(0)

start = len(scene.commands())
tl.click_play()
out["clicked"] = tl.state
play_a_while(box)  # the timer plays by the wall clock
out["playing"] = tl.state
out["playing_frame"] = box.frame
out["commands_while_playing"] = calls(scene.commands()[start:])
out["image_moved"] = bool(np.any(app.window.snapshot_view(0) != rest_image))
tl.click_play()
out["paused"] = tl.state
out["paused_frame"] = box.frame
app.process_events(0.2)
out["frame_after_pause"] = box.frame
out["commands_after_pause"] = calls(scene.commands()[start:])

start = len(scene.commands())
shown = []
scene.subscribe("ObjectUpdated", lambda e: shown.append(e["id"]))
tl.drag_slider([100, 200, 300])
out["drag_updates"] = shown.count(box.id)
out["dragged"] = tl.state
out["dragged_frame"] = box.frame
out["commands_after_drag"] = calls(scene.commands()[start:])

start = len(scene.commands())
pb = scene.animation.play(box, fps=30)  # from a script: the timer animates it
play_a_while(box)
out["script_frame"] = box.frame
out["script_state"] = tl.state
pb.stop()
out["commands_after_script"] = calls(scene.commands()[start:])
scene.undo(box)
app.process_events(0.05)
out["undone"] = tl.state
"""


@pytest.fixture(scope="module")
def result(display, tmp_path_factory, data_dir):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_skeleton")
    files = [data_dir / "animation" / "01_01.bvh", data_dir / "animation" / "test_mocapbank.bvh"]
    return run_app_script(display, tmp, files, SCRIPT)


def test_the_timeline_shows_the_skeleton_selected_in_the_object_list(result):
    assert result["first"]["name"] == "01_01.bvh" and result["first"]["last_frame"] == 2751
    assert result["first"]["animations"] == ["take"] and result["first"]["enabled"]
    assert result["first"]["button"] == "Play" and not result["first"]["playing"]
    assert result["selected"]["name"] == "test_mocapbank.bvh" and result["selected"]["last_frame"] == 454
    assert result["selected"]["label"] == "rest pose / 455 frames"
    assert set(result["primitives"]) == {"joint", "subtree", "bone"}


def test_play_runs_by_the_clock_and_pause_records_one_set_frame(result):
    assert result["clicked"]["playing"] and result["clicked"]["button"] == "Pause"
    assert result["playing"]["playing"] and result["playing_frame"] > 0
    assert result["commands_while_playing"] == []  # frames shown, none recorded
    assert result["image_moved"]  # the pose is drawn as it plays
    assert not result["paused"]["playing"] and result["paused"]["button"] == "Play"
    frame = result["paused_frame"]
    assert result["frame_after_pause"] == frame and frame >= result["playing_frame"]
    assert result["commands_after_pause"] == [["call", "set_frame", frame]]
    assert result["paused"]["slider"] == round(frame)


def test_dragging_the_slider_shows_frames_and_records_the_one_let_go(result):
    assert result["drag_updates"] >= 3  # each position shown while dragged
    dragged = result["dragged"]["slider"]
    assert abs(dragged - 300) <= 3 and result["dragged_frame"] == dragged
    assert result["commands_after_drag"] == [["call", "set_frame", dragged]]
    assert result["dragged"]["label"] == f"frame {dragged} / 454"


def test_a_playback_started_by_a_script_is_animated_and_undo_follows(result):
    assert result["script_state"]["playing"] and result["script_frame"] > 0
    assert [c[1] for c in result["commands_after_script"]] == ["set_frame"]
    assert result["undone"]["slider"] == result["dragged"]["slider"] and not result["undone"]["playing"]

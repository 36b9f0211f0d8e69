"""scene.show() / view.show(): the interactive viewer, driven as a notebook front end drives it (jupyter_rfb
event dicts in, frames out), and its PNG where no front end runs."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import openflipper as of
from openflipper.testing import assert_image_matches


def ev(kind, x=0.0, y=0.0, button=0, modifiers=(), **more):
    return {"type": kind, "x": x, "y": y, "button": button, "buttons": (button,) if button else (),
            "modifiers": modifiers, **more}


def drag(target, a, b, button=1, steps=4, modifiers=()):
    target.handle_event(ev("pointer_down", *a, button=button, modifiers=modifiers))
    for t in np.linspace(0, 1, steps + 1)[1:]:
        target.handle_event(ev("pointer_move", a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, modifiers=modifiers))
    target.handle_event(ev("pointer_up", *b, button=button, modifiers=modifiers))


@pytest.fixture
def spot():
    scene = of.Scene()
    return scene, scene.load(of.sample_path())


def test_without_a_front_end_the_viewer_is_its_png(spot):
    scene, _ = spot
    viewer = scene.show(160, 120)
    png = viewer._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    bundle = viewer._repr_mimebundle_()
    assert set(bundle) == {"image/png", "text/plain"}          # no kernel: no widget
    assert "openflipper.Viewer 160x120" in bundle["text/plain"]
    # The picture is the scene framed as scene.snapshot frames it.
    assert_image_matches(viewer.frame(), scene.snapshot(160, 120), max_differing_fraction=0)


def test_left_drag_orbits_like_the_views_own_navigation(spot):
    scene, _ = spot
    viewer = scene.show(160, 120)
    before = viewer.frame().copy()
    eye = np.array(viewer.view.camera.eye)
    drag(viewer, (80, 60), (120, 60))
    assert not np.allclose(viewer.view.camera.eye, eye)
    assert np.linalg.norm(viewer.view.camera.center) == pytest.approx(np.linalg.norm(scene.view(160, 120).view_all().camera.center))
    # The same drag sent as of.input events to a second view gives the same camera.
    other = scene.view(160, 120).view_all()
    for kind, x in (("mouse_press", 80), ("mouse_move", 90), ("mouse_move", 100), ("mouse_move", 110), ("mouse_move", 120),
                    ("mouse_release", 120)):
        other.send_input(of.input.InputEvent(kind, 0, x, 60, button="left" if kind != "mouse_move" else "", source="mouse"))
    assert np.allclose(other.camera.eye, viewer.view.camera.eye)
    assert not np.array_equal(viewer.frame(), before)


def test_wheel_zooms_and_shift_drag_pans(spot):
    scene, _ = spot
    viewer = scene.show(160, 120)
    cam = viewer.view.camera
    d0 = np.linalg.norm(np.subtract(cam.eye, cam.center))
    viewer.handle_event(ev("wheel", 80, 60, dx=0, dy=-100))       # wheel up: closer
    assert np.linalg.norm(np.subtract(cam.eye, cam.center)) < d0
    c0 = np.array(cam.center)
    drag(viewer, (80, 60), (100, 60), modifiers=("Shift",))
    assert not np.allclose(cam.center, c0)                        # panning moves the center, orbiting does not


def test_lasso_selects_through_scene_select_and_is_recorded(spot):
    scene, mesh = spot
    viewer = scene.show(160, 120, tool="lasso", primitive="face")
    polygon = [(50, 30), (110, 30), (110, 90), (50, 90)]
    viewer.handle_event(ev("pointer_down", *polygon[0], button=1))
    for p in polygon[1:]:
        viewer.handle_event(ev("pointer_move", *p))
    outline = viewer.frame()
    assert (outline[..., :3] == (255, 200, 0)).all(axis=-1).sum() > 100     # the lasso being drawn shows
    viewer.handle_event(ev("pointer_up", *polygon[-1], button=1))
    selected = np.flatnonzero(mesh.selection.faces)
    # The same lasso through scene.select on a fresh copy selects the same faces.
    ref_scene = of.Scene()
    ref = ref_scene.load(of.sample_path())
    ref_view = ref_scene.view(160, 120).view_all()
    expected = ref_scene.select(ref, "surface_lasso", "face", view=ref_view, polygon=polygon + [polygon[-1]])
    assert len(selected) > 50 and np.array_equal(selected, np.sort(expected))
    assert "select_faces" in scene.script_log()[-1]
    assert not (viewer.frame()[..., :3] == (255, 200, 0)).all(axis=-1).any()  # the outline went with the release


def test_a_click_with_the_pick_tool_picks_and_toggles(spot):
    scene, mesh = spot
    viewer = scene.show(160, 120, tool="pick", primitive="face")
    viewer.handle_event(ev("pointer_down", 80, 60, button=1))
    viewer.handle_event(ev("pointer_up", 80, 60, button=1))
    hit = viewer.last_pick
    assert hit is not None and hit.object is mesh
    assert hit == viewer.view.pick(80, 60)
    assert np.flatnonzero(mesh.selection.faces).tolist() == [hit.face]
    viewer.handle_event(ev("pointer_down", 2, 2, button=1))         # the background: nothing picked, nothing changes
    viewer.handle_event(ev("pointer_up", 2, 2, button=1))
    assert viewer.last_pick is None and mesh.selection.faces.sum() == 1


def test_scene_changes_refresh_the_frame(spot):
    scene, mesh = spot
    viewer = scene.show(160, 120)
    calls = []
    viewer.on_change(lambda: calls.append(1))
    first = viewer.frame().copy()
    assert not viewer.stale
    scene.plugins.smoother.smooth(mesh, iterations=30)
    assert viewer.stale and calls
    assert not np.array_equal(viewer.frame(), first)
    scene.undo(mesh)
    assert np.array_equal(viewer.frame(), first)


def test_resize_event_resizes_the_view_in_device_pixels(spot):
    scene, _ = spot
    viewer = scene.show(160, 120)
    viewer.handle_event({"type": "resize", "width": 100, "height": 80, "ratio": 2.0})
    assert (viewer.view.width, viewer.view.height) == (200, 160)
    assert viewer.frame().shape == (160, 200, 4)


def test_widget_streams_frames_and_takes_events(spot):
    scene, mesh = spot
    viewer = scene.show(160, 120)
    widget = viewer.widget
    frame = widget.canvas.get_frame()
    assert frame.shape == (120, 160, 3) and np.array_equal(frame, viewer.frame()[..., :3])
    # Controls: tool, primitive, renderer, draw mode.
    widget.tool.value = "lasso"
    assert viewer.tool == "lasso"
    widget.draw_mode.value = "flat+wireframe"
    assert set(viewer.view.draw_mode.split("+")) == {"flat", "wireframe"} and viewer.stale
    widget.renderer.value = "normals"
    assert viewer.view.renderer == "normals"
    n_commands = len(scene.commands())
    drag(widget.canvas, (40, 20), (120, 100), steps=2)          # a straight stroke encloses nothing
    assert not mesh.selection.faces.any() and len(scene.commands()) == n_commands
    widget.canvas.handle_event(ev("pointer_down", 40, 20, button=1))
    for p in ((120, 20), (120, 100)):
        widget.canvas.handle_event(ev("pointer_move", *p))
    widget.canvas.handle_event(ev("pointer_up", 40, 100, button=1))
    assert mesh.selection.faces.any()
    # A changed scene asks the canvas for a new frame.
    widget.canvas._rfb_draw_requested = False
    scene.plugins.selection.clear_selection(mesh)
    assert widget.canvas._rfb_draw_requested


def test_view_show_keeps_the_views_viewports(spot):
    scene, _ = spot
    view = scene.view(200, 100, layout="horizontal")
    view.view_all()
    left, right = view.viewports
    right.draw_mode = "wireframe"
    viewer = view.show()
    assert viewer.view is view
    eye_left = np.array(left.camera.eye)
    drag(viewer, (150, 50), (180, 50))                            # in the right viewport: only its camera moves
    assert np.allclose(left.camera.eye, eye_left) and not np.allclose(right.camera.eye, eye_left)


def test_importing_openflipper_and_showing_without_a_kernel_loads_no_jupyter():
    code = ("import sys, openflipper as of; s = of.Scene(); s.load(of.sample_path()); s.show(64, 48)._repr_mimebundle_();"
            "print(sorted({m.split('.')[0] for m in sys.modules} & {'jupyter_rfb', 'ipywidgets', 'IPython', 'anywidget',"
            " 'moderngl', 'PySide6', 'PyQt6'}))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


def test_a_closed_or_forgotten_viewer_stops_following_the_scene(spot):
    import gc

    scene, mesh = spot
    viewer = scene.show(64, 48)
    calls = []
    viewer.on_change(lambda: calls.append(1))
    viewer.close()
    scene.plugins.smoother.smooth(mesh, iterations=1)
    assert calls == []
    import weakref

    forgotten = scene.show(64, 48)
    ref = weakref.ref(forgotten)
    del forgotten
    gc.collect()
    assert ref() is None                               # the scene's subscription does not keep a viewer alive
    scene.plugins.smoother.smooth(mesh, iterations=1)  # and events after it went are harmless

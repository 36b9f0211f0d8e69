"""The app's viewports repaint on events, not by polling (under Xvfb, as tests_py/test_app.py):
an idle window renders no frame; a camera moved from the console and an algorithm run from it
each repaint, and what the window then shows on screen (read back from the X server, not
painted again) is the new frame."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper.testing import assert_image_matches
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

DRIVE = r"""
app.window.view_size = (200, 150)
mesh = app.scene.load(SAMPLE)
app.process_events(0.3)
frames = lambda: app.window.frames_rendered
start = frames()
app.process_events(1.0)  # nothing happens: nothing to draw
out["idle"] = frames() - start

before = frames()
app.test.console_type("of.app.view.viewports[0].camera.orbit(60, 15)")
app.process_events(0.2)
out["after_console_camera"] = frames() - before
ox, oy = app.window.view_origin
screen = app.window.snapshot(from_screen=True)  # as displayed: no new paint
np.save(f"{OUT_DIR}/screen.npy", screen[oy:oy + 150, ox:ox + 200])
out["frames_screen_grab"] = frames()

before = frames()
app.test.console_type("scene.plugins.smoother.smooth(scene.objects[0], iterations=3)")
app.process_events(0.2)
out["after_console_algorithm"] = frames() - before

start = frames()
app.process_events(1.0)
out["idle_again"] = frames() - start

# Docks whose timers run Python every second (each run compares the view's state once): still no frame.
app.window.show_dock("Network")
app.window.show_dock("Devices")
app.process_events(0.2)
start = frames()
app.process_events(2.5)
out["idle_with_python_timers"] = frames() - start
np.save(f"{OUT_DIR}/frame.npy", app.view.snapshot())
cam = app.view.viewports[0].camera
out["camera"] = {"eye": cam.eye, "center": cam.center, "up": cam.up}
"""


@pytest.fixture(scope="module")
def repaint_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_repaint")
    body = f"SAMPLE = {str(of.sample_path())!r}\nOUT_DIR = {str(tmp)!r}\n" + DRIVE
    return tmp, run_app_script(display, tmp, [], body)


def test_an_idle_window_renders_nothing(repaint_run):
    _, r = repaint_run
    assert r["idle"] == 0 and r["idle_again"] == 0 and r["idle_with_python_timers"] == 0


def test_a_camera_moved_from_the_console_repaints_the_window(repaint_run):
    tmp, r = repaint_run
    assert r["after_console_camera"] >= 1
    # What the screen shows is the orbited camera's frame: compare with a headless render of that camera.
    scene = of.Scene()
    scene.load(of.sample_path())
    v = scene.view(200, 150)
    cam = r["camera"]
    v.camera.look_at(cam["eye"], cam["center"], cam["up"])
    headless = v.snapshot()
    assert_image_matches(np.load(tmp / "screen.npy"), headless, max_differing_fraction=0.05, name="orbited_from_console")
    unmoved = scene.view(200, 150).view_all().snapshot()
    assert np.abs(unmoved.astype(int) - headless.astype(int)).max() > 50  # the orbit changed the picture


def test_an_algorithm_run_from_the_console_repaints(repaint_run):
    _, r = repaint_run
    assert r["after_console_algorithm"] >= 1

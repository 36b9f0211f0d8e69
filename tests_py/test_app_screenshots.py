"""Screenshots of the whole desktop-app window (under Xvfb, as tests_py/test_app.py) against
stored references, with a tolerance for font rendering: the quad layout with a mesh in four
cameras, and a Designer panel loaded as a dock. Besides the references, each viewport's part of
the quad screenshot is compared with that viewport's own render."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import openflipper as of
from openflipper.testing import assert_image_matches
from test_app import REFERENCES, display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

UI_FILE = Path(__file__).parent / "fixtures" / "ui" / "smooth_panel.ui"
# Text is drawn by the machine's fonts: a few percent of the window's pixels may differ, the rest may not.
FONTS = {"max_differing_fraction": 0.03, "max_histogram_distance": 0.02}

DRIVE = r"""
app.window.show_dock("Python console")  # the log's lines name temporary paths
app.window.view_size = (640, 480)
mesh = app.scene.load(SAMPLE)
mesh.name = "bunny"
app.window.layout = "quad"
app.process_events(0.2)
eyes = [(0, 0, 1), (1, 0, 0), (0, 1, 0.01), (1, 1, 1)]
for vp, eye in zip(app.view.viewports, eyes):
    vp.camera.look_at(eye, (0, 0, 0), (0, 1, 0))
    vp.view_all()
app.view.viewports[3].draw_mode = "wireframe"
app.window.active_view = 0
app.process_events(0.2)
np.save(OUT_DIR + "/quad.npy", app.window.snapshot())
out["origin"] = list(app.window.view_origin)
out["rects"] = [list(vp.rect) for vp in app.view.viewports]
for i, vp in enumerate(app.view.viewports):
    np.save(f"{OUT_DIR}/quad_view_{i}.npy", vp.snapshot())
app.window.layout = "single"
panel = app.window.load_ui(UI_FILE, dock="right")
app.process_events(0.2)
np.save(OUT_DIR + "/panel.npy", app.window.snapshot())
"""


@pytest.fixture(scope="module")
def shots(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_shots")
    head = f"SAMPLE = {str(of.sample_path())!r}\nUI_FILE = {str(UI_FILE)!r}\nOUT_DIR = {str(tmp)!r}\n"
    return tmp, run_app_script(display, tmp, [], head + DRIVE)


def test_quad_layout_window_matches_its_reference(shots):
    tmp, _ = shots
    assert_image_matches(np.load(tmp / "quad.npy"), REFERENCES / "window_quad.png", **FONTS)


def test_each_viewport_of_the_quad_screenshot_is_its_own_render(shots):
    tmp, r = shots
    win = np.load(tmp / "quad.npy")
    ox, oy = r["origin"]
    for i, (x, y, w, h) in enumerate(r["rects"]):
        part = win[oy + y:oy + y + h, ox + x:ox + x + w]
        view = np.load(tmp / f"quad_view_{i}.npy")
        assert part.shape == view.shape
        # The window draws each viewport's frame and its label on top of the render.
        assert_image_matches(part, view, max_differing_fraction=0.05, name=f"quad_view_{i}")
    renders = [np.load(tmp / f"quad_view_{i}.npy") for i in range(4)]
    assert all(not np.array_equal(renders[0], other) for other in renders[1:])  # four cameras, four images


def test_window_with_a_loaded_ui_panel_matches_its_reference(shots):
    tmp, _ = shots
    assert_image_matches(np.load(tmp / "panel.npy"), REFERENCES / "window_ui_panel.png", **FONTS)

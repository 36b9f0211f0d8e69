"""Quad-buffered stereo in the desktop app (under Xvfb, as tests_py/test_app.py). Xvfb's llvmpipe
visuals have no stereo buffers, so what is checked here is the refusal: asked for from Python or
the View > Stereo menu, "quad_buffer" is refused with the reason in the log and a RuntimeError, the
viewport keeps its mode (and renders the same image), and the menu entry is disabled and says why.
One run asks for no stereo buffers, the other asks for them (OPENFLIPPER_STEREO_BUFFERS=1), which
Qt answers with the nearest format it can get: one without."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

DRIVE = r"""
app.window.view_size = (200, 150)
app.scene.load(SAMPLE)
app.view.view_all()
vp = app.view.viewports[0]
vp.stereo = "anaglyph"
before = app.view.snapshot()
out["reason"] = app.view._v.quad_buffer_unavailable()
try:
    vp.stereo = "quad_buffer"
    out["raised"] = None
except RuntimeError as exc:
    out["raised"] = str(exc)
out["mode_after"] = vp.stereo
out["same_image"] = bool((app.view.snapshot() == before).all())
out["menu_quad"] = app.test.menu_entry("View/Stereo/quad_buffer")
out["menu_anaglyph_checked"] = app.test.menu_entry("View/Stereo/anaglyph")["checked"]
app.test.menu("View/Stereo/quad_buffer")  # disabled: a click does nothing
out["mode_after_menu"] = vp.stereo
try:
    vp.stereo = "quad_bufer"
except Exception as exc:
    out["typo"] = type(exc).__name__ + ": " + str(exc)
out["mode_after_typo"] = vp.stereo
out["records"] = app.window.log_records(30)
"""


@pytest.fixture(scope="module", params=["not_asked", "asked"])
def stereo_run(request, display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_stereo")
    mp = pytest.MonkeyPatch()
    if request.param == "asked":
        mp.setenv("OPENFLIPPER_STEREO_BUFFERS", "1")
    else:
        mp.delenv("OPENFLIPPER_STEREO_BUFFERS", raising=False)
    try:
        return request.param, run_app_script(display, tmp, [], f"SAMPLE = {str(of.sample_path())!r}\n" + DRIVE)
    finally:
        mp.undo()


def test_quad_buffer_is_refused_with_the_reason_and_the_mode_stays(stereo_run):
    asked, r = stereo_run
    reason = r["reason"]
    assert reason.startswith("quad_buffer stereo needs a GL context with stereo buffers: ")
    if asked == "not_asked":
        assert "none were asked for" in reason and "OPENFLIPPER_STEREO_BUFFERS=1" in reason
    else:  # asked, and llvmpipe under Xvfb has no stereo visual
        assert "did not grant" in reason
    assert r["raised"] == reason
    assert r["mode_after"] == "anaglyph" and r["same_image"]
    warnings = [m for level, source, m in r["records"] if level == 30 and source == "app" and reason in m]
    assert warnings == ["viewport 0: " + reason]


def test_the_menu_entry_says_quad_buffer_is_unavailable(stereo_run):
    _, r = stereo_run
    entry = r["menu_quad"]
    assert entry["text"] == "quad_buffer (unavailable)"
    assert not entry["enabled"] and not entry["checked"]
    assert entry["tooltip"] == r["reason"]
    assert r["menu_anaglyph_checked"]
    assert r["mode_after_menu"] == "anaglyph"


def test_an_unknown_stereo_mode_fails_and_leaves_the_mode(stereo_run):
    _, r = stereo_run
    assert "quad_bufer" in r["typo"]
    assert r["mode_after_typo"] == "anaglyph"

"""The desktop app's split views (under Xvfb, as tests_py/test_app.py): each viewport is its own
widget in QSplitters; dragging a divider with the mouse resizes the viewports, and each
viewport's snapshot then matches a headless render of its camera at its new size (same
matrices, pixels within rounding); what each pane shows in the window is its viewport's image;
a viewport maximizes over the whole area and comes back; the split is kept in the session."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper.testing import assert_image_matches
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

EYES = [(0, 0, 1), (1, 0, 0.2), (0.3, 1, 0.2), (1, 1, 1)]

DRIVE = r"""
app.window.view_size = (600, 400)
mesh = app.scene.load(SAMPLE)
app.window.layout = "horizontal"
app.process_events(0.2)
out["horizontal_before"] = {"rects": [list(vp.rect) for vp in app.view.viewports], "sizes": app.window.split_sizes}
app.test.drag_divider(0, -120)
app.process_events(0.2)

def record(tag):
    win = app.window.snapshot()
    np.save(f"{OUT_DIR}/{tag}_window.npy", win)
    shots = []
    for i, vp in enumerate(app.view.viewports):
        if vp.width == 0:
            shots.append(None)
            continue
        vp.camera.look_at(EYES[i], (0, 0, 0), (0, 1, 0))
        vp.view_all()
        np.save(f"{OUT_DIR}/{tag}_{i}.npy", vp.snapshot())
        shots.append({"rect": list(vp.rect), "view_matrix": vp.view_matrix.tolist(), "projection_matrix": vp.projection_matrix.tolist()})
    app.process_events(0.2)
    np.save(f"{OUT_DIR}/{tag}_window.npy", app.window.snapshot())
    out[tag] = {"views": shots, "sizes": app.window.split_sizes, "origin": list(app.window.view_origin)}

record("horizontal")
app.window.layout = "quad"
app.process_events(0.2)
app.test.drag_divider(0, 70)   # the rows
app.test.drag_divider(1, -90)  # the top row's columns
app.process_events(0.2)
record("quad")
app.window.maximized = 2
app.process_events(0.2)
record("maximized")
app.window.maximized = -1
app.process_events(0.2)
out["restored_rects"] = [list(vp.rect) for vp in app.view.viewports]
of.app.save_session(OUT_DIR + "/split.ofs")
import json
with open(OUT_DIR + "/split.ofs") as f:
    saved = json.load(f)
out["session_split"] = saved["split_sizes"]
app.window.split_sizes = [[200, 200], [300, 300], [300, 300]]
of.app.restore_session(OUT_DIR + "/split.ofs")
out["split_after_restore"] = app.window.split_sizes
"""


@pytest.fixture(scope="module")
def views_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_views")
    head = f"SAMPLE = {str(of.sample_path())!r}\nOUT_DIR = {str(tmp)!r}\nEYES = {EYES!r}\n"
    return tmp, run_app_script(display, tmp, [], head + DRIVE)


def headless(eye, w, h):
    scene = of.Scene()
    scene.load(of.sample_path())
    v = scene.view(w, h)
    v.camera.look_at(eye, (0, 0, 0), (0, 1, 0))
    v.view_all()
    return v


def check_views(tmp, r, tag):
    views = r[tag]["views"]
    win = np.load(tmp / f"{tag}_window.npy")
    ox, oy = r[tag]["origin"]
    for i, shot in enumerate(views):
        if shot is None:
            continue
        x, y, w, h = shot["rect"]
        img = np.load(tmp / f"{tag}_{i}.npy")
        assert img.shape == (h, w, 4)
        v = headless(EYES[i], w, h)
        np.testing.assert_allclose(np.array(shot["view_matrix"]), v.view_matrix, rtol=0, atol=1e-12)
        np.testing.assert_allclose(np.array(shot["projection_matrix"]), v.projection_matrix, rtol=0, atol=1e-12)
        assert np.any(img[..., :3] != 255, axis=-1).mean() > 0.05  # the mesh is in view
        # Same renderer, same camera, another context (the window's vs our EGL): at most rounding differences.
        assert np.abs(img.astype(int) - v.snapshot().astype(int)).max() <= 2, (tag, i)
        # What the pane shows is that image (under the frame and label the window draws on top).
        assert_image_matches(win[oy + y:oy + y + h, ox + x:ox + x + w], img, max_differing_fraction=0.05, name=f"{tag}_pane_{i}")


def test_dragging_the_divider_resizes_both_viewports(views_run):
    _, r = views_run
    (x0, y0, w0, h0), (x1, y1, w1, h1) = r["horizontal_before"]["rects"]
    (a0, b0, v0, g0), (a1, b1, v1, g1) = [v["rect"] for v in r["horizontal"]["views"]]
    assert abs(w0 - w1) <= 1  # equal halves at first
    assert v0 == w0 - 120 and v1 == w1 + 120 and a1 == x1 - 120
    assert g0 == h0 and g1 == h1
    assert r["horizontal"]["sizes"][0] == [v0, v1]


def test_each_viewport_matches_a_headless_render_at_its_new_size(views_run):
    tmp, r = views_run
    check_views(tmp, r, "horizontal")


def test_quad_dividers_drag_and_each_viewport_matches_headless(views_run):
    tmp, r = views_run
    rects = [v["rect"] for v in r["quad"]["views"]]
    top, bottom = rects[0][3], rects[2][3]
    assert top - bottom in (139, 140, 141)  # the rows' divider went 70 px down from the middle
    assert rects[1][2] - rects[0][2] in (179, 180, 181)  # the top row's went 90 px left
    assert abs(rects[2][2] - rects[3][2]) <= 1  # the bottom row's stayed
    check_views(tmp, r, "quad")


def test_a_maximized_viewport_fills_the_area_and_the_split_comes_back(views_run):
    tmp, r = views_run
    views = r["maximized"]["views"]
    assert [v is None for v in views] == [True, True, False, True]
    assert views[2]["rect"] == [0, 0, 600, 400]
    check_views(tmp, r, "maximized")
    assert r["restored_rects"] == [v["rect"] for v in r["quad"]["views"]]


def test_the_split_is_saved_with_the_session(views_run):
    _, r = views_run
    assert r["session_split"] == r["quad"]["sizes"]
    assert r["split_after_restore"] == r["quad"]["sizes"]

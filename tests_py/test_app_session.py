"""A desktop-app session saved, the app restarted, the session restored (under Xvfb, as
tests_py/test_app.py): each viewport's snapshot, the points and the selection masks are the
same as before the save, bit for bit, with groups and an orthographic camera's zoom; a file that
is not a session is refused with its reason."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

FIRST = r"""
app.window.view_size = (400, 300)
mesh = app.scene.load(SAMPLE)
app.scene.plugins.smoother.smooth(mesh, iterations=3)
mask = np.zeros(mesh.n_faces, dtype=bool)
mask[::7] = True
mesh.selection.faces = mask
mesh.name = "smoothed"
group = app.scene.add_group("parts")
app.scene.set_parent(mesh, group)
app.window.layout = "horizontal"
app.process_events(0.1)
left, right = app.view.viewports
left.camera.look_at((0, 0, 1), (0, 0, 0), (0, 1, 0))
left.view_all()
right.camera.look_at((1, 0.5, 0.5), (0, 0, 0), (0, 1, 0))
right.view_all()
right.draw_mode = "wireframe"
right.camera.orthographic()
right.camera.zoom(1.7)  # an orthographic zoom changes the visible height, not the eye
app.window.active_view = 1
for i, vp in enumerate(app.view.viewports):
    np.save(f"{OUT_DIR}/before_{i}.npy", vp.snapshot())
np.save(f"{OUT_DIR}/before_points.npy", np.asarray(mesh.points))
np.save(f"{OUT_DIR}/before_mask.npy", np.asarray(mesh.selection.faces))
of.app.save_session(SESSION)
"""

SECOND = r"""
app.window.view_size = (400, 300)
of.app.restore_session(SESSION)
mesh = next(o for o in app.scene.objects if o.type_name != "Group")
out["names"] = [o.name for o in app.scene.objects]
out["types"] = [o.type_name for o in app.scene.objects]
out["mesh_parent"] = app.scene.object(mesh.parent_id).name if mesh.parent_id >= 0 else None
out["listed"] = app.window.object_list()
cam = app.view.viewports[1].camera
out["right_camera"] = {"orthographic": cam.is_orthographic, "half_height": cam.ortho_half_height, "eye": cam.eye,
                       "center": cam.center, "fovy_deg": cam.fovy_deg}
out["layout"] = app.window.layout
out["active_view"] = app.window.active_view
out["draw_modes"] = [vp.draw_mode for vp in app.view.viewports]
for i, vp in enumerate(app.view.viewports):
    np.save(f"{OUT_DIR}/after_{i}.npy", vp.snapshot())
np.save(f"{OUT_DIR}/after_points.npy", np.asarray(mesh.points))
np.save(f"{OUT_DIR}/after_mask.npy", np.asarray(mesh.selection.faces))
with open(f"{OUT_DIR}/not_a_session.json", "w") as f:
    f.write('{"objects": []}')
try:
    of.app.restore_session(f"{OUT_DIR}/not_a_session.json")
except ValueError as exc:
    out["bad_file"] = str(exc)
out["names_after_bad_file"] = [o.name for o in app.scene.objects]
"""


@pytest.fixture(scope="module")
def session_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_session")
    (tmp / "first").mkdir()
    (tmp / "second").mkdir()
    head = f"SAMPLE = {str(of.sample_path())!r}\nOUT_DIR = {str(tmp)!r}\nSESSION = {str(tmp / 's.ofs')!r}\n"
    run_app_script(display, tmp / "first", [], head + FIRST)
    # Its own settings folder: the layout comes from the session, not from the first run's preferences.
    return tmp, run_app_script(display, tmp / "second", [], head + SECOND)


def test_restore_after_a_restart_gives_the_same_snapshots_points_and_selection(session_run):
    tmp, r = session_run
    assert r["names"] == ["parts", "smoothed"] and r["layout"] == "horizontal" and r["active_view"] == 1
    assert r["draw_modes"][1] == "wireframe"
    for i in range(2):
        before, after = np.load(tmp / f"before_{i}.npy"), np.load(tmp / f"after_{i}.npy")
        assert before.shape == after.shape and (before[..., :3] != 255).any()  # the mesh is in view
        np.testing.assert_array_equal(after, before)
    np.testing.assert_array_equal(np.load(tmp / "after_points.npy"), np.load(tmp / "before_points.npy"))
    mask = np.load(tmp / "after_mask.npy")
    np.testing.assert_array_equal(mask, np.arange(mask.size) % 7 == 0)


def test_groups_come_back_with_their_members(session_run):
    _, r = session_run
    assert r["types"] == ["Group", "TriangleMesh"] and r["mesh_parent"] == "parts"
    rows = {row[0]: row[3] for row in r["listed"]}  # name -> the parent's name in the object list
    assert rows == {"parts": "", "smoothed": "parts"}


def test_an_orthographic_camera_comes_back_with_its_zoom(session_run):
    _, r = session_run
    cam = r["right_camera"]
    assert cam["orthographic"]
    # orthographic() takes the half height the perspective view has at the center; zoom(1.7) divides it.
    distance = np.linalg.norm(np.subtract(cam["eye"], cam["center"]))
    expected = distance * np.tan(np.radians(cam["fovy_deg"]) / 2) / 1.7
    assert cam["half_height"] == pytest.approx(expected, rel=1e-12)
    # (the snapshots of the viewport before and after, compared in the test above, show the same zoom)


def test_a_file_that_is_not_a_session_is_refused_and_changes_nothing(session_run):
    _, r = session_run
    assert "not an openflipper session" in r["bad_file"]
    assert r["names_after_bad_file"] == ["parts", "smoothed"]

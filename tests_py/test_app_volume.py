"""A volume mesh in the desktop app (under Xvfb, as test_app.py runs it):
the object list shows it with its type, the View menu offers its own draw
modes and draws them, the selection toolbar offers its primitives, and
the toolbox has the volume plug-in's operations (cut, quality colors); Tools > Cut plane gives a
handle that a drag in a viewport moves, one recorded cut per drag, the kept / cut / removed cells
checked against numpy."""
from __future__ import annotations

import numpy as np
import pytest

from test_app import display, run_app_script  # noqa: F401  (display: the module's Xvfb fixture)

SCRIPT = r"""
(vm,) = app.scene.objects
out["object_types"] = app.window.object_types()
view = app.view.viewports[0]
view.camera.view_all()
app.test.menu("View/Draw modes/flat")
flat = view.snapshot()
app.test.menu("View/Draw modes/cells_shrunk")
out["menu_draw_mode"] = view.draw_mode
view.draw_mode = "cells_shrunk"
shrunk = view.snapshot()
bg = flat[0, 0]
out["flat_pixels"] = int(np.any(flat != bg, axis=-1).sum())
out["shrunk_pixels"] = int(np.any(shrunk != bg, axis=-1).sum())
vm.target = True
out["primitives"] = app.window.selection_primitives
out["toolbox"] = app.window.toolbox_functions
"""


def test_a_volume_mesh_in_the_app(display, tmp_path, data_dir):  # noqa: F811
    result = run_app_script(display, tmp_path, [data_dir / "volume" / "bunny_tet.mesh"], SCRIPT)
    assert ["bunny_tet.mesh", "TetrahedralMesh"] in result["object_types"]
    assert "cells_shrunk" in result["menu_draw_mode"]
    # shrunk cells leave gaps: fewer pixels than the boundary, but the bunny still shows
    assert 0.3 * result["flat_pixels"] < result["shrunk_pixels"] < result["flat_pixels"]
    assert {"volume.cut", "volume.color_by_quality"} <= set(result["toolbox"])
    assert set(result["primitives"]) == {"vertex", "edge", "face", "cell"}


CUT = r"""
import openflipper.app_cut_plane as cp
(vm,) = app.scene.objects
vp = app.view.viewports[0]
vp.camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0))  # x to the right on screen
vp.view_all()
app.test.menu("Tools/Cut plane of a volume mesh")
handle = cp._panel[0]
out["opened"] = {"plane": vm.cut_plane, "position": handle.position, "ring": app.view.has_pointer,
                 "sides": vm.cut_sides().tolist()}
lo, hi = vm.bounding_box()
a, b = (vp.camera.project((x, 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]))) for x in (lo[0], hi[0]))
out["box_px"] = [a[0], b[0]]
before_log, before_view = len(app.scene.script_log()), vp.view_matrix.tolist()
handle.dragging = True
x0, y = 0.5 * (a[0] + b[0]), 0.5 * vp.height
app.test.drag(0, [(x0, y), (x0 - 10, y + 3), (x0 - 25, y + 5), (x0 - 40, y + 5)])
out["dragged"] = {"plane": vm.cut_plane, "position": handle.position, "sides": vm.cut_sides().tolist(),
                  "new_log": app.scene.script_log()[before_log:], "camera_kept": vp.view_matrix.tolist() == before_view}
handle.dragging = False
out["points"] = np.asarray(vm.points).tolist()
out["cells"] = np.asarray(vm.cells).tolist()
"""


def expected_sides(points, cells, point, normal):
    """0 kept, 1 cut, 2 removed: removed when every corner lies on the side the normal points to."""
    d = (np.asarray(points)[np.asarray(cells)] - point) @ normal
    return np.where((d > 0).all(axis=1), 2, np.where((d > 0).any(axis=1), 1, 0))


def test_the_cut_plane_handle_follows_a_drag_and_records_one_cut(display, tmp_path, data_dir):  # noqa: F811
    r = run_app_script(display, tmp_path, [data_dir / "volume" / "bunny_tet.mesh"], CUT)
    points, cells = np.asarray(r["points"]), np.asarray(r["cells"])
    lo, hi = points.min(axis=0), points.max(axis=0)
    opened = r["opened"]
    assert opened["position"] == 0.5 and opened["ring"]
    point, normal = (np.asarray(v) for v in opened["plane"])
    np.testing.assert_allclose(point, 0.5 * (lo + hi), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(normal, [1, 0, 0])
    np.testing.assert_array_equal(opened["sides"], expected_sides(points, cells, point, normal))
    # A drag 40 px to the left moves the plane by 40 px of the box's on-screen width.
    dragged = r["dragged"]
    left, right = r["box_px"]
    assert dragged["position"] == pytest.approx(0.5 - 40 / (right - left), abs=1e-9)
    point, normal = (np.asarray(v) for v in dragged["plane"])
    assert point[0] == pytest.approx(lo[0] + dragged["position"] * (hi[0] - lo[0]), abs=1e-12)
    sides = np.asarray(dragged["sides"])
    np.testing.assert_array_equal(sides, expected_sides(points, cells, point, normal))
    assert (sides == 2).sum() > (np.asarray(opened["sides"]) == 2).sum()  # more of the bunny is cut away
    assert [line.split("(")[0] for line in dragged["new_log"]] == ["scene.plugins.volume.cut"]  # one cut, at the release
    assert dragged["camera_kept"]  # the handle took the drag, navigation did not

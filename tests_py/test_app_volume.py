"""A volume mesh in the desktop app (under Xvfb, as test_app.py runs it):
the object list shows it with its type, the View menu offers its own draw
modes and draws them, the selection toolbar offers its primitives, and
the toolbox has the volume plug-in's operations (cut, quality colors)."""
from __future__ import annotations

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

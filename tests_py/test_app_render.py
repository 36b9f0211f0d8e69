"""Rendering in the desktop app (under Xvfb, as tests_py/test_app.py): the tiled high-resolution
snapshot of the window's view, the 3D pointer following the mouse, the opacity slider of the
object list, vertex and edge selections drawn, and a renderer and stereo mode per viewport from
the View menu.

References: the window's own direct render (tiles put together give the same image, as
tests_py/test_render_tiles.py asks of headless views) and headless EGL renders of the same
cameras here (another context: at most rounding differences, as tests_py/test_app_views.py)."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

W, H = 240, 180
EYE = (0.3, 0.4, 1.0)
POINTER_PX = (120, 95)  # on the bunny (asserted below)

DRIVE = r"""
app.window.view_size = (W, H)
mesh = app.scene.load(SAMPLE)
app.process_events(0.1)
app.view.viewports[0].camera.look_at(EYE, (0, 0, 0), (0, 1, 0))
app.view.view_all()
save = lambda tag, img: np.save(f"{OUT_DIR}/{tag}.npy", img)
save("direct", app.view.snapshot())
save("tiled", app.view.snapshot(W, H, tile_size=50))  # 5 x 4 tiles
save("large", app.window.snapshot_large(3 * W, 3 * H, tile_size=256, path=f"{OUT_DIR}/large.png"))
save("after", app.view.snapshot())  # the window's own frame again
out["max_image_size"] = app.view.max_image_size
try:
    app.window.snapshot_large(W, H, tile_size=-1)
except ValueError as exc:
    out["bad_tile"] = str(exc)

# the 3D pointer follows the mouse
app.window.pointer = True
app.test.hover(0, *POINTER_PX)
app.process_events(0.05)
out["pointer_on_surface"] = app.view.has_pointer
save("pointer", app.window.snapshot_view(0))
app.test.hover(0, 3, 3)  # the background
app.process_events(0.05)
out["pointer_on_background"] = app.view.has_pointer
app.window.pointer = False

# the opacity slider of the object list
app.test.object_list_opacity(mesh.id, 40)
out["opacity"] = mesh.opacity
out["opacity_log"] = app.scene.script_log()[-1]
save("translucent", app.window.snapshot_view(0))
app.test.console_type("scene.objects[0].opacity = 0.7")
app.process_events(0.05)
out["slider_after_console"] = app.test.object_list_opacity_shown(mesh.id)
mesh.opacity = 1.0

# selections of vertices and edges drawn (the selection draw mode, from the View menu, with the shading)
vmask, emask = np.arange(mesh.n_vertices) % 5 == 0, np.arange(mesh.n_edges) % 7 == 0
mesh.selection.vertices, mesh.selection.edges = vmask, emask
app.test.menu("View/Draw modes/selection")
out["selection_mode"] = app.view.viewports[0].draw_mode
save("selection", app.window.snapshot_view(0))
app.test.menu("View/Draw modes/selection")
mesh.selection.vertices, mesh.selection.edges = np.zeros_like(vmask), np.zeros_like(emask)

# a renderer and a stereo mode per viewport: the View menu acts on the active one
app.window.layout = "horizontal"
app.process_events(0.1)
for vp in app.view.viewports:
    vp.camera.look_at(EYE, (0, 0, 0), (0, 1, 0))
app.view.view_all()
app.window.active_view = 1
app.test.menu("View/Stereo/anaglyph")
app.window.active_view = 0
app.test.menu("View/Renderer/dual_depth_peeling")
out["stereo"] = [vp.stereo for vp in app.view.viewports]
out["renderers"] = [vp.renderer for vp in app.view.viewports]
out["sizes"] = [list(vp.rect[2:]) for vp in app.view.viewports]
for i in range(2):
    save(f"split_{i}", app.window.snapshot_view(i))
"""


@pytest.fixture(scope="module")
def render_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_render")
    head = (f"SAMPLE = {str(of.sample_path())!r}\nOUT_DIR = {str(tmp)!r}\nW, H = {W}, {H}\nEYE = {EYE!r}\n"
            f"POINTER_PX = {POINTER_PX!r}\n")
    return tmp, run_app_script(display, tmp, [], head + DRIVE)


def headless(w, h, **viewport):
    scene = of.Scene()
    mesh = scene.load(of.sample_path())
    v = scene.view(w, h)
    v.camera.look_at(EYE, (0, 0, 0), (0, 1, 0))
    v.view_all()
    for name, value in viewport.items():
        setattr(v, name, value)
    return mesh, v


def differing(a, b, levels=2) -> int:
    return int((np.abs(a.astype(int) - b.astype(int)).max(axis=-1) > levels).sum())


def test_a_tiled_snapshot_of_the_window_view_equals_its_direct_render(render_run):
    tmp, r = render_run
    direct, tiled = np.load(tmp / "direct.npy"), np.load(tmp / "tiled.npy")
    assert direct.shape == tiled.shape == (H, W, 4)
    assert (direct[..., :3] != 255).any(axis=-1).mean() > 0.05  # the bunny is in view
    # Rasterization through the sub-frusta may move an edge's coverage by a rounding step: a few pixels at most.
    assert differing(tiled, direct) <= 0.002 * W * H
    np.testing.assert_array_equal(np.load(tmp / "after.npy"), direct)  # the window renders at its own size again
    assert r["max_image_size"] >= 2048 and "tile_size" in r["bad_tile"]


def test_a_large_snapshot_matches_a_headless_render_and_is_written_as_png(render_run):
    tmp, _ = render_run
    large = np.load(tmp / "large.npy")
    assert large.shape == (3 * H, 3 * W, 4)
    np.testing.assert_array_equal(of.read_png(str(tmp / "large.png")), large)
    _, v = headless(W, H)
    reference = v.snapshot(3 * W, 3 * H)  # fits one render here: no tiles
    assert differing(large, reference) <= 0.002 * large.shape[0] * large.shape[1]


def test_the_3d_pointer_follows_the_mouse_onto_the_surface(render_run):
    tmp, r = render_run
    assert r["pointer_on_surface"] and not r["pointer_on_background"]
    shown = np.load(tmp / "pointer.npy")
    _, v = headless(W, H)
    plain = v.snapshot()
    assert v.pointer_at(*POINTER_PX) is not None  # the pixel is on the bunny
    with_pointer = v.snapshot()
    assert differing(with_pointer, plain) > 10  # the ring shows (a small one: 2% of the diagonal)
    assert differing(shown, with_pointer) <= 0.002 * W * H  # at the place and depth headless puts it


def test_the_opacity_slider_sets_the_recorded_opacity_and_follows_the_console(render_run):
    tmp, r = render_run
    kept = float(np.float32(0.4))  # opacity is stored as a float32, and recorded as kept
    assert r["opacity"] == kept
    assert r["opacity_log"].endswith(f".opacity = {kept!r}"), r["opacity_log"]
    assert r["slider_after_console"] == 70
    mesh, v = headless(W, H)
    mesh.opacity = 0.4
    translucent = np.load(tmp / "translucent.npy")
    assert differing(translucent, v.snapshot()) <= 0.002 * W * H
    mesh.opacity = 1.0
    assert differing(translucent, v.snapshot()) > 0.02 * W * H  # and it is not the opaque picture


def test_each_viewport_keeps_its_own_renderer_and_stereo_mode(render_run):
    tmp, r = render_run
    assert r["stereo"] == ["off", "anaglyph"]
    assert r["renderers"][0] == "dual_depth_peeling" and r["renderers"][1] != "dual_depth_peeling"
    for i, expected in enumerate(({"renderer": "dual_depth_peeling"}, {"renderer": r["renderers"][1], "stereo": "anaglyph"})):
        w, h = r["sizes"][i]
        _, v = headless(w, h, **expected)
        shot = np.load(tmp / f"split_{i}.npy")
        assert differing(shot, v.snapshot()) <= 0.002 * w * h, i
    left = np.load(tmp / "split_1.npy")
    assert (left[..., 0].astype(int) - left[..., 2].astype(int) != 0).any()  # red and blue differ: two eyes


def test_vertex_and_edge_selections_are_drawn_as_headless(render_run):
    tmp, r = render_run
    assert r["selection_mode"] == "smooth+selection"
    mesh, v = headless(W, H, draw_mode="smooth+selection")
    mesh.selection.vertices = np.arange(mesh.n_vertices) % 5 == 0
    mesh.selection.edges = np.arange(mesh.n_edges) % 7 == 0
    shot, reference = np.load(tmp / "selection.npy"), v.snapshot()
    red = lambda img: (img[..., 0] > 230) & (img[..., 1] < 60) & (img[..., 2] < 60)  # the selection colour
    assert red(reference).sum() > 1000
    # The window's context is not forward-compatible, as headless: its selected edges are 3 px wide too.
    np.testing.assert_array_equal(red(shot), red(reference))
    assert differing(shot, reference) <= 0.002 * W * H

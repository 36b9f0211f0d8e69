"""What a new user finds by asking: help(), reprs, dir(of.app), `openflipper render --help`, and a scalar field
shown with a colormap in one call."""
from __future__ import annotations

import pydoc
import subprocess
import sys

import numpy as np
import pytest

import openflipper as of
from openflipper.view import Camera, Viewport

VIRIDIS_0 = (0.267004, 0.004874, 0.329415)   # matplotlib's viridis table, first and last entries
VIRIDIS_1 = (0.993248, 0.906157, 0.143936)


def test_help_of_scene_leads_to_the_plugins():
    text = pydoc.render_doc(of.Scene, renderer=pydoc.plaintext)
    assert "scene.plugins" in text and "entry to every algorithm" in text


@pytest.mark.parametrize("method, words", [("orbit", ("degrees", "up axis", "right axis")),
                                           ("pan", ("pixels", "cursor")),
                                           ("zoom", ("> 1", "closer"))])
def test_camera_navigation_says_units_and_directions(method, words):
    doc = getattr(Camera, method).__doc__
    assert doc and all(w in doc for w in words), doc


def test_camera_doc_matches_what_orbit_and_zoom_do():
    view = of.Scene().view(100, 100)
    cam = view.camera.look_at((0, 0, 5), (0, 0, 0))
    cam.orbit(90)                       # documented: the eye moves to its left (-x from +z looking at -z)
    assert np.allclose(cam.eye, (-5, 0, 0), atol=1e-9)
    cam.look_at((0, 0, 5), (0, 0, 0)).orbit(0, 90)   # documented: the eye rises
    assert np.allclose(cam.eye, (0, 5, 0), atol=1e-9)
    cam.look_at((0, 0, 5), (0, 0, 0)).zoom(2)         # documented: closer
    assert np.allclose(cam.eye, (0, 0, 2.5))


def test_view_objects_have_readable_reprs():
    scene = of.Scene()
    view = scene.view(120, 80, layout="horizontal")
    assert repr(view.camera).startswith("<openflipper.Camera of viewport 0: eye=(") and "perspective fovy=45" in repr(view.camera)
    assert repr(view.viewports[1]) == "<openflipper.Viewport 1 of a horizontal view: 60x80 renderer='shaded' draw_mode='smooth'>"
    assert repr(view).startswith("<openflipper.View 120x80 horizontal")
    assert repr(view.show()).startswith("<openflipper.Viewer 120x80 horizontal tool='navigate'")
    for cls in (of.View, Camera, Viewport, of.View.camera):
        assert cls.__doc__ and len(cls.__doc__) > 40


def test_dir_of_app_shows_the_app_not_its_imports():
    import openflipper.app as app

    names = dir(app)
    assert {"scene", "view", "window", "quit"} <= set(names)
    assert not {"argparse", "code", "glob", "os", "sys", "View", "_core"} & set(names)


def test_render_help_lists_renderers_draw_modes_and_post_processors():
    r = subprocess.run([sys.executable, "-m", "openflipper", "render", "--help"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    from openflipper import _core

    of.plugins.ensure_loaded()
    text = " ".join(r.stdout.split())
    for title, names in (("renderers:", _core.renderer_names()), ("draw modes", _core.draw_mode_names()),
                         ("post-processors", _core.post_processor_names())):
        assert title in text
        assert all(n in text for n in names)
    assert "shaded" in text and "sobel" in text and "hidden_line" in text


def test_show_scalars_colors_vertices_through_the_colormap(scene):
    mesh = scene.load(of.sample_path())
    values = mesh.points[:, 1].copy()                  # height
    viewer = mesh.show_scalars(values, cmap="viridis")
    colors = mesh.vertex_colors
    assert np.allclose(colors[np.argmin(values), :3], VIRIDIS_0, atol=2e-3)
    assert np.allclose(colors[np.argmax(values), :3], VIRIDIS_1, atol=2e-3)
    assert "vertex_colors" in viewer.view.draw_mode
    img = viewer.frame()
    # The picture shows the colormap: the lowest rows of the mesh dark purple, the top yellow-ish.
    rows = np.flatnonzero((img[..., :3] < 250).any(axis=(1, 2)))
    top, bottom = img[rows[0] + 3], img[rows[-1] - 3]
    fg = lambda row: row[(row[:, :3] < 250).any(axis=1), :3].astype(float).mean(axis=0)
    assert fg(top)[0] > fg(bottom)[0] and fg(top)[2] < fg(bottom)[2] + 60
    # Recorded: a replay has the same colors.
    again = of.Scene()
    again.replay(scene.script_log())
    assert np.array_equal(again.objects[0].vertex_colors, colors)


def test_show_scalars_per_face_nan_and_range(scene):
    mesh = scene.load(of.sample_path())
    values = np.arange(mesh.n_faces, dtype=float)
    values[0] = np.nan
    viewer = mesh.show_scalars(values, cmap="viridis", vmin=1, vmax=2)
    fc = mesh.face_colors
    assert np.allclose(fc[0], (0.5, 0.5, 0.5, 1))                     # NaN: gray
    assert np.allclose(fc[1, :3], VIRIDIS_0, atol=2e-3) and np.allclose(fc[-1, :3], VIRIDIS_1, atol=2e-3)  # clamped
    assert "face_colors" in viewer.view.draw_mode


def test_show_scalars_refuses_bad_input_clearly(scene):
    mesh = scene.load(of.sample_path())
    with pytest.raises(ValueError, match=r"need 2930 \(vertices\) or 5856 \(faces\) values.*got shape \(7,\)"):
        mesh.show_scalars(np.zeros(7))
    with pytest.raises(ValueError, match="not found"):
        mesh.show_scalars(np.zeros(mesh.n_vertices), cmap="no-such-map")
    assert mesh.vertex_colors is None or not np.any(mesh.vertex_colors)   # nothing was set
    free = of.TriangleMesh.from_arrays(np.eye(3), np.array([[0, 1, 2]]))
    with pytest.raises(ValueError, match="in no scene"):
        free.show_scalars(np.zeros(3))


def test_show_scalars_is_every_objects_method_and_names_the_types_with_colors(scene):
    cloud = scene.add(of.PointCloud.from_arrays(np.random.default_rng(1).random((50, 3))))
    cloud.show_scalars(cloud.points[:, 2])
    assert cloud.colors.shape == (50, 4) and np.ptp(cloud.colors[:, :3]) > 0.5
    curve = scene.add(of.BSplineCurve(degree=3, control_points=[[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0]]))
    with pytest.raises(TypeError, match="has no per-vertex or per-face colors.*TriangleMesh, PolyMesh, PointCloud"):
        curve.show_scalars(np.zeros(4))
    patched = [name for name in dir(of._core) if "show_scalars" in getattr(getattr(of._core, name), "__dict__", {})]
    assert patched == ["DataObject"]          # one binding, nothing added to classes at import

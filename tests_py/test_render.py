"""Rendering: pixels, depth, viewports, selection highlight, caches, state, errors."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import openflipper as of
from openflipper import _core
from gl_qt_loaded import DEFINE_GL_OR_QT_LOADED

BG = 255


def mask(img):
    return np.any(img[..., :3] != BG, axis=-1)


def tri_mesh(V, F):
    return of.TriangleMesh.from_arrays(np.asarray(V, dtype=np.float64), np.asarray(F, dtype=np.int64))


def coverage(cam, tri, w, h):
    """Pixels whose centers lie strictly inside the projected triangle."""
    p = np.array([cam.project(v)[:2] for v in tri])
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    def edge(a, b):
        return (b[0] - a[0]) * (ys - a[1]) - (b[1] - a[1]) * (xs - a[0])
    e = [edge(p[0], p[1]), edge(p[1], p[2]), edge(p[2], p[0])]
    return (e[0] > 0) & (e[1] > 0) & (e[2] > 0) | (e[0] < 0) & (e[1] < 0) & (e[2] < 0)


def ortho_view(scene, w=64, h=48):
    v = scene.view(w, h)
    v.camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0))
    v.camera.orthographic()
    return v


def test_import_loads_no_gl():
    code = DEFINE_GL_OR_QT_LOADED + "import openflipper\nsys.exit(1 if gl_or_qt_loaded() else 0)\n"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_triangle_covers_exactly_its_pixels(scene):
    tri = [(-0.61, -0.43, 0), (0.73, -0.29, 0), (0.07, 0.67, 0)]
    scene.add(tri_mesh(tri, [(0, 1, 2)]))
    v = ortho_view(scene)
    v.draw_mode = "flat"
    img = v.snapshot()
    assert img.shape == (48, 64, 4) and img.dtype == np.uint8
    expected = coverage(v.camera, tri, 64, 48)
    assert expected.sum() > 60
    np.testing.assert_array_equal(mask(img), expected)



READBACK_SCRIPT = """
import sys, numpy as np, openflipper as of
s = of.Scene()
s.add(of.TriangleMesh.from_arrays(np.array([(-0.61, -0.43, 0.1), (0.73, -0.29, -0.2), (0.07, 0.67, 0.3)]), np.array([(0, 1, 2)])))
v = s.view(61, 47)  # odd sizes: the middle row stays where it is when rows are turned over
v.camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0))
v.camera.view_all()
img, depth = v.snapshot(depth=True)
np.savez(sys.argv[1], img=img, depth=depth)
"""


@pytest.mark.parametrize("no_invert", ["0", "1"])
def test_both_read_back_paths_give_top_row_first(tmp_path, no_invert):
    """Mesa reads rows turned over (GL_MESA_pack_invert); other drivers swap them after the read: both must agree
    with the camera: the triangle's top vertex lands in the image's upper rows, and color and depth match."""
    out = tmp_path / "r.npz"
    env = {**__import__("os").environ, "OPENFLIPPER_GL_NO_PACK_INVERT": no_invert}
    subprocess.run([sys.executable, "-c", READBACK_SCRIPT, str(out)], env=env, check=True)
    r = np.load(out)
    img, depth = r["img"], r["depth"]
    covered = mask(img)
    assert np.array_equal(covered, depth < 1.0)
    rows = np.flatnonzero(covered.any(axis=1))
    top_col = np.flatnonzero(covered[rows[0]])  # the apex (0.07, 0.67) is right of the middle, at the top
    assert rows[0] < 47 / 2 < rows[-1] and top_col.mean() > 61 / 2 - 3
    assert covered[rows[-1]].sum() > covered[rows[0]].sum()  # the base is at the bottom, wide


def test_orthographic_cube_silhouette_area(scene):
    V = [(x, y, z) for x in (-.5, .5) for y in (-.5, .5) for z in (-.5, .5)]
    F = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    scene.add(tri_mesh(V, F))
    v = scene.view(100, 80)
    v.camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0))
    v.camera.orthographic()
    v.camera.view_all()
    v.draw_mode = "smooth"
    m = mask(v.snapshot())
    half_h = 1.0 / v.projection_matrix[1, 1]
    side_px = 80 / (2 * half_h)
    assert abs(m.sum() - side_px ** 2) <= 4 * side_px + 4


def test_depth_matches_camera_math(scene):
    scene.add(tri_mesh([(-1, -1, 0.2), (1, -1, 0.2), (0, 1, 0.2)], [(0, 1, 2)]))
    v = scene.view(64, 64)
    v.camera.look_at((0, 0, 4), (0, 0, 0), (0, 1, 0))
    v.camera.perspective(fovy_deg=45)
    depth = v.snapshot_depth()
    assert depth.dtype == np.float32 and depth.shape == (64, 64)
    assert depth[0, 0] == 1.0
    expected = v.camera.project((0, 0, 0.2))[2]
    P, Vm = v.projection_matrix, v.view_matrix
    clip = P @ Vm @ np.array([0, 0, 0.2, 1.0])
    assert abs(expected - (clip[2] / clip[3] * 0.5 + 0.5)) < 1e-12
    assert abs(depth[32, 32] - expected) < 1e-5


def test_wireframe_pixels_lie_on_projected_edges(scene):
    tri = [(-0.7, -0.6, 0), (0.8, -0.5, 0), (0.1, 0.7, 0)]
    scene.add(tri_mesh(tri, [(0, 1, 2)]))
    v = ortho_view(scene, 80, 60)
    v.draw_mode = "wireframe"
    m = mask(v.snapshot())
    assert m.sum() > 50
    p = np.array([v.camera.project(x)[:2] for x in tri])
    ys, xs = np.nonzero(m)
    pts = np.stack([xs + 0.5, ys + 0.5], 1)
    dist = np.full(len(pts), np.inf)
    for a, b in ((0, 1), (1, 2), (2, 0)):
        ab = p[b] - p[a]
        t = np.clip(((pts - p[a]) @ ab) / (ab @ ab), 0, 1)
        dist = np.minimum(dist, np.linalg.norm(pts - (p[a] + t[:, None] * ab), axis=1))
    assert dist.max() <= 1.0
    assert not m[30, 40]  # inside the triangle: no fill


def test_two_viewports_show_their_own_cameras(scene, data_dir):
    scene.load(data_dir / "meshes" / "bunny.off")
    v = scene.view(96, 48, layout="horizontal")
    left, right = v.viewports
    assert left.rect == (0, 0, 48, 48) and right.rect == (48, 0, 48, 48)
    right.camera.orbit(90)
    img = v.snapshot()
    for vp, cols in ((left, slice(0, 48)), (right, slice(48, 96))):
        single = scene.view(48, 48)
        single.camera.look_at(vp.camera.eye, vp.camera.center, vp.camera.up)
        single.camera.set_near_far(vp.camera.near, vp.camera.far)
        np.testing.assert_allclose(single.projection_matrix, vp.projection_matrix)
        np.testing.assert_array_equal(single.snapshot(), img[:, cols])
    assert not np.array_equal(img[:, :48], img[:, 48:])


def test_selection_highlight_changes_exactly_selected_faces(scene):
    V = [(-0.83, -0.71, 0), (0.79, -0.67, 0), (0.81, 0.73, 0), (-0.77, 0.69, 0)]
    mesh = scene.add(tri_mesh(V, [(0, 1, 2), (0, 2, 3)]))
    v = ortho_view(scene, 64, 64)
    v.draw_mode = "flat"
    before = v.snapshot()
    sel = np.array([True, False])
    mesh.selection.faces = sel
    mesh.update(of.Update.SELECTION)
    after = v.snapshot()
    changed = np.any(before != after, axis=-1)
    expected = coverage(v.camera, [V[0], V[1], V[2]], 64, 64)
    np.testing.assert_array_equal(changed, expected)
    # only the selection bytes went to the GPU
    assert 0 < _core.gpu_upload_bytes(mesh) <= 16


def test_gl_state_restored(scene, data_dir):
    scene.load(data_dir / "meshes" / "bunny.off")
    v = scene.view(32, 32)
    v.snapshot()
    before = _core.gl_state()
    for r in ("shaded", "classic", "normals", "depth"):
        v.renderer = r
        v.draw_mode = "flat+wireframe"
        v.snapshot()
        assert _core.gl_state() == before, r


@pytest.mark.parametrize("renderer", ["shaded", "classic", "normals", "depth"])
def test_real_meshes_every_renderer_and_draw_mode(data_dir, renderer):
    scene = of.Scene()
    scene.load(data_dir / "meshes" / "bunny.off")
    scene.load(data_dir / "meshes" / "torus_quad.off")
    modes = ["points", "wireframe", "hidden_line", "flat", "smooth", "vertex_colors", "face_colors", "flat+wireframe"]
    v = scene.view(48, 36)
    v.renderer = renderer
    images = {}
    for mode in modes:
        v.draw_mode = mode
        img = v.snapshot()
        assert mask(img).sum() > 20, mode
        assert np.array_equal(img, v.snapshot()), f"{mode}: not deterministic"
        images[mode] = img
    if renderer == "shaded":
        assert not np.array_equal(images["flat"], images["smooth"])
        assert not np.array_equal(images["wireframe"], images["hidden_line"])


def test_scene_snapshot_png_roundtrip(scene, data_dir, tmp_path):
    scene.load(data_dir / "meshes" / "bunny.off")
    img, depth = scene.snapshot(40, 30, renderer="shaded", draw_mode="smooth", depth=True)
    assert img.shape == (30, 40, 4) and depth.shape == (30, 40)
    assert (depth < 1).sum() == mask(img).sum()
    path = tmp_path / "a.png"
    _core.write_png(str(path), img)
    np.testing.assert_array_equal(_core.read_png(str(path)), img)
    assert scene._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"


def test_post_processors(scene, data_dir):
    scene.load(data_dir / "meshes" / "bunny.off")
    v = scene.view(48, 48)
    plain = v.snapshot()
    v.post_processors = ["sobel"]
    edges = v.snapshot()
    assert (edges[..., :3].sum(-1) < plain[..., :3].sum(-1)).sum() > 10
    v.post_processors = ["grayscale"]
    gray = v.snapshot()
    assert np.array_equal(gray[..., 0], gray[..., 1]) and np.array_equal(gray[..., 1], gray[..., 2])


def test_bad_input(scene):
    v = scene.view(16, 16)
    with pytest.raises(ValueError, match="shaded"):
        v.renderer = "nope"
    with pytest.raises(ValueError, match="smooth"):
        v.draw_mode = "glossy"
    with pytest.raises(ValueError, match="sobel"):
        v.post_processors = ["nope"]
    with pytest.raises(ValueError):
        scene.view(0, 10)
    with pytest.raises(ValueError, match="exceeds the largest side"):  # at the call, not at the next snapshot
        scene.view(100000, 8)


def test_camera_math():
    s = of.Scene()
    v = s.view(200, 100)
    cam = v.camera
    cam.look_at((1, 2, 5), (0, 0, 0), (0, 1, 0))
    x, y, z = cam.project((0, 0, 0))
    assert abs(x - 100) < 1e-9 and abs(y - 50) < 1e-9
    w = cam.unproject(37.5, 12.5, 0.3)
    p = cam.project(w)
    assert np.allclose(p, (37.5, 12.5, 0.3))
    Vm = v.view_matrix
    assert Vm.shape == (4, 4) and Vm.dtype == np.float64
    assert np.allclose(Vm @ np.array([1, 2, 5, 1.0]), (0, 0, 0, 1))
    cam.orthographic()
    assert v.projection_matrix[3, 3] == 1.0


def test_cli_render(data_dir, tmp_path):
    import argparse

    from openflipper import cli_render

    parser = argparse.ArgumentParser()
    cli_render.add_parser(parser.add_subparsers())
    out = tmp_path / "o.png"
    args = parser.parse_args(["render", str(data_dir / "meshes" / "bunny.off"), "-o", str(out), "--size", "40x30",
                              "--renderer", "shaded", "--draw-mode", "flat+wireframe", "--view", "iso"])
    assert cli_render.run(args) == 0
    img = _core.read_png(str(out))
    assert img.shape == (30, 40, 4) and mask(img).sum() > 20
    bad = parser.parse_args(["render", str(data_dir / "meshes" / "bunny.off"), "-o", str(out), "--renderer", "nope"])
    assert cli_render.run(bad) == 2


@pytest.mark.parametrize("samples", [0, 4])
def test_post_processing_stays_in_its_viewport_with_and_without_msaa(samples):
    scene = of.Scene()
    mesh = scene.load(of.sample_path())
    mesh.base_color = (1.0, 0.2, 0.2)
    view = scene.view(200, 100, layout="horizontal", samples=samples)
    view.view_all()
    view.viewports[0].post_processors = ["grayscale"]
    img = view.snapshot().astype(int)
    left, right = img[:, :100, :3], img[:, 100:, :3]
    assert np.ptp(left, axis=2).max() <= 1, "the left viewport is grayscale"
    assert np.ptp(right, axis=2).max() > 100, "the right viewport keeps its red"

"""Rendering of B-splines and primitive objects through their node and GPU
geometry hooks, against independent references: geomdl evaluates the
curves and surfaces, numpy projects them with the view's matrices, and the
pixels they cover are compared with the snapshot's lit pixels.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper import _core
from test_bspline import geomdl_curve
from test_python_type import BG, in_polygon, project, segment_distance

geomdl = pytest.importorskip("geomdl")
from geomdl import BSpline  # noqa: E402

W, H = 160, 120
RED = np.array([255, 26, 26])


def wave():
    """A cubic in the z = 0 plane, with a repeated interior knot."""
    P = np.array([[-0.9, -0.3, 0], [-0.6, 0.5, 0], [-0.2, -0.5, 0], [0.1, 0.45, 0], [0.4, -0.4, 0], [0.7, 0.3, 0], [0.9, -0.2, 0]])
    U = [0, 0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1, 1]
    return of.BSplineCurve(degree=3, control_points=P, knots=U)


def dome():
    """A bicubic height field over [-0.8, 0.8] x [-0.6, 0.6]."""
    nu, nv = 5, 4
    P = np.zeros((nu, nv, 3))
    P[..., 0], P[..., 1] = np.meshgrid(np.linspace(-0.8, 0.8, nu), np.linspace(-0.6, 0.6, nv), indexing="ij")
    P[..., 2] = 0.3 * np.cos(P[..., 0]) * np.cos(P[..., 1])
    return of.BSplineSurface(degree=(3, 3), control_points=P)


def geomdl_surface(s):
    g = BSpline.Surface()
    g.degree_u, g.degree_v = s.degree
    g.ctrlpts_size_u, g.ctrlpts_size_v = s.control_net_shape
    g.ctrlpts = np.asarray(s.control_points).reshape(-1, 3).tolist()
    g.knotvector_u, g.knotvector_v = np.asarray(s.knots_u).tolist(), np.asarray(s.knots_v).tolist()
    return g


def top_view(scene, mode):
    view = scene.view(W, H)
    view.camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0)).view_all().orthographic()
    view.draw_mode = mode
    return view


def lit_of(img):
    return np.any(img[..., :3] != BG, axis=-1)


def pixel_centers(mask):
    ys, xs = np.nonzero(mask)
    return np.stack([xs + 0.5, ys + 0.5], axis=1)


def polyline_distance(q, win):
    return np.min([segment_distance(q, win[i], win[i + 1]) for i in range(len(win) - 1)], axis=0)


def covered_pixels(win):
    """Pixels that contain a projected point."""
    mask = np.zeros((H, W), dtype=bool)
    x, y = np.floor(win[:, 0]).astype(int), np.floor(win[:, 1]).astype(int)
    ok = (x >= 0) & (x < W) & (y >= 0) & (y < H)
    mask[y[ok], x[ok]] = True
    return mask


def dilate(mask, r=1):
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(mask, dy, 0), dx, 1)
    return out


def erode(mask, r=1):
    return ~dilate(~mask, r)


def test_the_types_have_node_gpu_and_selector_hooks():
    of.Scene.selectors()  # loads the type plug-ins
    for t in ("BSplineCurve", "BSplineSurface"):
        info = _core._type_info(t)
        assert {"node", "gpu", "selector"} <= set(info["hooks"])
        assert {"wireframe", "control_net", "control_points", "knots"} <= set(info["draw_modes"])
    assert _core._type_info("BSplineSurface")["draw_modes"][0] == "smooth"
    for t in ("Plane", "Sphere", "Light", "Camera", "Coordsys"):
        assert {"node", "gpu"} <= set(_core._type_info(t)["hooks"])


def test_curve_renders_as_geomdl_evaluates_it(scene):
    c = scene.add(wave())
    view = top_view(scene, "wireframe")
    lit = lit_of(view.snapshot())
    ref = np.array(geomdl_curve(c).evaluate_list(np.linspace(0, 1, 2001).tolist()))
    win = project(view, ref)
    # Every lit pixel lies within a pixel of the curve, and the curve has a lit pixel within 1 px everywhere.
    assert polyline_distance(pixel_centers(lit), win).max() <= 1.0 + 0.1
    assert (covered_pixels(win) & ~dilate(lit)).sum() == 0
    assert lit.sum() > 100


def test_control_polygon_and_knot_markers_are_their_own_modes(scene):
    c = scene.add(wave())
    P = np.asarray(c.control_points)
    view = top_view(scene, "control_net")
    lit = lit_of(view.snapshot())
    win = project(view, P)
    assert polyline_distance(pixel_centers(lit), win).max() <= 1.1
    assert (covered_pixels(np.concatenate([win[i] + np.linspace(0, 1, 200)[:, None] * (win[i + 1] - win[i]) for i in range(len(P) - 1)]))
            & ~dilate(lit)).sum() == 0
    # Knot markers: blobs at C(u_i) for the distinct knots, nowhere else; a selected knot in red.
    c.selection.knots = np.asarray(c.knots) == 0.5  # a double knot: both markers
    view.draw_mode = "knots"
    img = view.snapshot()
    lit = lit_of(img)
    knots = np.unique(np.asarray(c.knots))
    marks = project(view, np.array(geomdl_curve(c).evaluate_list(knots.tolist())))
    d = np.min(np.linalg.norm(pixel_centers(lit)[:, None] - marks[None], axis=2), axis=1)
    assert d.max() <= 5.5
    assert all(lit[int(y) - 1:int(y) + 2, int(x) - 1:int(x) + 2].all() for x, y in marks)
    red = np.all(np.abs(img[..., :3].astype(int) - RED) <= 2, axis=-1)
    at_half = marks[list(knots).index(0.5)]
    assert red.any() and np.linalg.norm(pixel_centers(red) - at_half, axis=1).max() <= 5.5
    # Control points: selected ones in red, the rest not.
    c.selection.control_points = np.arange(len(P)) == 2
    view.draw_mode = "control_points"
    img = view.snapshot()
    red = np.all(np.abs(img[..., :3].astype(int) - RED) <= 2, axis=-1)
    assert np.linalg.norm(pixel_centers(red) - win[2], axis=1).max() <= 5.5
    assert np.min(np.linalg.norm(pixel_centers(lit_of(img))[:, None] - win[None], axis=2), axis=1).max() <= 5.5


def test_surface_silhouette_matches_a_dense_geomdl_sampling(scene):
    s = scene.add(dome())
    view = top_view(scene, "smooth")
    img = view.snapshot()
    lit = lit_of(img)
    g = geomdl_surface(s)
    g.sample_size = 300
    win = project(view, np.array(g.evalpts))
    covered = covered_pixels(win)
    assert (lit & ~dilate(covered)).sum() == 0
    assert (erode(covered) & ~lit).sum() == 0 and lit.sum() > 0.9 * covered.sum()
    # Smooth shading: the normals vary across the dome, so do the shades (a flat top view of one
    # facet would give one); flat shading differs from smooth.
    assert len(np.unique(img[lit][:, 0])) > 10
    view.draw_mode = "flat"
    assert not np.array_equal(view.snapshot(), img)


def test_surface_control_net_mode_draws_the_net(scene):
    s = scene.add(dome())
    view = top_view(scene, "control_net")
    lit = lit_of(view.snapshot())
    P = np.asarray(s.control_points)
    rows = [project(view, P[i]) for i in range(P.shape[0])] + [project(view, P[:, j]) for j in range(P.shape[1])]
    q = pixel_centers(lit)
    assert np.min([polyline_distance(q, r) for r in rows], axis=0).max() <= 1.1
    assert lit.sum() > 200


def test_teapot_group_renders(scene, data_dir):
    group = scene.load(data_dir / "nurbs" / "teapot")
    view = scene.view(W, H)
    view.camera.look_at((0, -8, 4), (0, 0, 1.5), (0, 0, 1))
    view.draw_mode = "smooth"
    lit = lit_of(view.snapshot())
    assert lit.sum() > 0.1 * W * H


def test_primitives_render(scene):
    sphere = scene.add(of.Sphere(center=(0.2, -0.1, 0), radius=0.5))
    view = top_view(scene, "smooth")
    lit = lit_of(view.snapshot())
    c = project(view, np.array([[0.2, -0.1, 0], [0.7, -0.1, 0]]))
    r = np.linalg.norm(c[1] - c[0])
    d = np.linalg.norm(np.stack(np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5), -1) - c[0], axis=-1)
    assert lit[d < r - 1.0].all() and not lit[d > r + 1.0].any()
    scene.remove(sphere)
    scene.add(of.Plane(point=(0, 0, 0), normal=(0, 0, 1), width=1.0, height=0.6))
    lit = lit_of(view.snapshot())
    corners = project(view, np.array([[-0.5, -0.3, 0], [0.5, -0.3, 0], [0.5, 0.3, 0], [-0.5, 0.3, 0]]))
    grid = np.stack(np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5), -1).reshape(-1, 2)
    inside = in_polygon(corners, grid).reshape(H, W)
    assert (lit & ~dilate(inside)).sum() == 0 and (erode(inside) & ~lit).sum() == 0 and inside.sum() > 1000


def test_coordsys_axes_in_their_colors(scene):
    scene.add(of.Coordsys(size=0.5))
    view = scene.view(W, H)
    view.camera.look_at((1, 1, 5), (0, 0, 0), (0, 1, 0)).view_all().orthographic()
    view.draw_mode = "wireframe"
    img = view.snapshot()[..., :3].astype(int)
    o, x, y = project(view, np.array([[0, 0, 0], [0.5, 0, 0], [0, 0.5, 0]]))
    for end, rgb in ((x, (255, 0, 0)), (y, (0, 255, 0))):
        mask = np.all(np.abs(img - rgb) <= 2, axis=-1)
        assert mask.sum() >= 0.8 * np.abs(end - o).max()
        assert segment_distance(pixel_centers(mask), o, end).max() <= 1.0

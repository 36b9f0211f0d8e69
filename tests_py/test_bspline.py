"""B-spline curves and surfaces against independent implementations (geomdl,
splipy: test-only references) and analytic values."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

geomdl = pytest.importorskip("geomdl")
splipy = pytest.importorskip("splipy")
from geomdl import BSpline, NURBS, fitting, operations  # noqa: E402


def random_curve(rng, p=3, n=9, rational=False, clamped=True, repeat=False):
    if clamped:
        inner = np.sort(rng.uniform(0.05, 0.95, n - p - 1))
        if repeat and len(inner) >= 2:
            inner[1] = inner[0]
        U = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    else:
        U = np.sort(rng.uniform(0, 10, n + p + 1))
    P = rng.uniform(-1, 1, (n, 3))
    w = rng.uniform(0.3, 2.0, n) if rational else None
    return of.BSplineCurve(degree=p, control_points=P, knots=U, weights=w)


def geomdl_curve(c):
    g = NURBS.Curve() if c.is_rational else BSpline.Curve()
    g.degree = c.degree
    if c.is_rational:
        w = np.asarray(c.weights)
        g.ctrlptsw = np.column_stack([np.asarray(c.control_points) * w[:, None], w]).tolist()
    else:
        g.ctrlpts = np.asarray(c.control_points).tolist()
    g.knotvector = np.asarray(c.knots).tolist()
    return g


def circle():
    s = np.sqrt(0.5)
    P = [[1, 0, 0], [1, 1, 0], [0, 1, 0], [-1, 1, 0], [-1, 0, 0], [-1, -1, 0], [0, -1, 0], [1, -1, 0], [1, 0, 0]]
    U = [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
    return of.BSplineCurve(degree=2, control_points=P, knots=U, weights=[1, s, 1, s, 1, s, 1, s, 1])


@pytest.mark.parametrize("p,n,rational,repeat", [(1, 5, False, False), (2, 8, True, True), (3, 10, False, True), (4, 9, True, False), (5, 12, False, False)])
def test_curve_evaluation_and_derivatives_match_geomdl(p, n, rational, repeat):
    rng = np.random.default_rng(p * 10 + n)
    c = random_curve(rng, p, n, rational, repeat=repeat)
    g = geomdl_curve(c)
    t = np.linspace(0, 1, 301)
    np.testing.assert_allclose(c.evaluate(t), np.array(g.evaluate_list(t.tolist())), atol=1e-12)
    d = c.derivatives(t[::10], order=2)
    assert d.shape == (len(t[::10]), 3, 3)
    ref = np.array([g.derivatives(float(x), order=2) for x in t[::10]])
    np.testing.assert_allclose(d, ref, atol=1e-9 * max(1.0, np.abs(ref).max()))


def test_unclamped_curves_match_splipy():
    rng = np.random.default_rng(3)
    for p in (2, 3, 4):
        c = random_curve(rng, p, 9, clamped=False)
        basis = splipy.BSplineBasis(order=p + 1, knots=np.asarray(c.knots))
        ref = splipy.Curve(basis, np.asarray(c.control_points))
        a, b = c.domain
        t = np.linspace(a, b, 257)
        np.testing.assert_allclose(c.evaluate(t), ref(t), atol=1e-12)
        np.testing.assert_allclose(c.derivatives(t, order=1)[:, 1], ref.derivative(t, d=1), atol=1e-9)


def test_rational_quadratic_circle_lies_on_the_circle():
    c = circle()
    p = c.evaluate(np.linspace(0, 1, 10_000))
    assert np.abs(np.hypot(p[:, 0], p[:, 1]) - 1).max() <= 1e-12
    assert c.arc_length() == pytest.approx(2 * np.pi, abs=1e-10)
    assert c.info()["length"] == pytest.approx(2 * np.pi, abs=1e-9)


def test_knot_insertion_matches_geomdl_and_keeps_the_curve(scene):
    rng = np.random.default_rng(11)
    c = scene.add(random_curve(rng, 3, 9, rational=True))
    t = np.linspace(0, 1, 10_000)
    before = c.evaluate(t)
    g = geomdl_curve(c)
    operations.insert_knot(g, [0.5], [2])
    scene.plugins.bspline.insert_knot(c, u=0.5, times=2)
    assert c.n_control_points == 11
    np.testing.assert_allclose(np.asarray(c.knots), g.knotvector, atol=0)
    np.testing.assert_allclose(np.asarray(c.control_points), np.array(g.ctrlpts), atol=1e-12)
    assert np.abs(c.evaluate(t) - before).max() <= 1e-12


@pytest.mark.parametrize("clamped", [True, False])
def test_degree_elevation_matches_splipy_and_keeps_the_curve(scene, clamped):
    rng = np.random.default_rng(21)
    c = scene.add(random_curve(rng, 3, 8, clamped=clamped, repeat=clamped))
    knots, points = np.array(c.knots), np.array(c.control_points)
    a, b = c.domain
    t = np.linspace(a, b, 10_000)
    before = c.evaluate(t)
    scene.plugins.bspline.elevate_degree(c, times=2)
    assert c.degree == 5
    assert np.abs(c.evaluate(t) - before).max() <= 1e-12
    if clamped:  # splipy raises the order of clamped curves with the same knot rule
        ref = splipy.Curve(splipy.BSplineBasis(order=4, knots=knots), points)
        ref.raise_order(2)
        np.testing.assert_allclose(np.asarray(c.knots), ref.knots(0, with_multiplicities=True), atol=1e-15)
        np.testing.assert_allclose(np.asarray(c.control_points), ref.controlpoints, atol=1e-12)


def test_refinement_keeps_the_curve(scene):
    c = scene.add(circle())
    t = np.linspace(0, 1, 10_000)
    before = c.evaluate(t)
    scene.plugins.bspline.refine(c, segments=5)
    assert c.n_knots == 12 + 4 * 4
    assert np.abs(c.evaluate(t) - before).max() <= 1e-12
    scene.plugins.bspline.refine(c, knots=[0.11, 0.11, 0.9])
    assert np.abs(c.evaluate(t) - before).max() <= 1e-12


def test_closest_point_and_inversion():
    c = circle()
    q = np.array([[2.0, 0.0, 0.0], [0.0, 0.5, 0.3], [-3.0, -3.0, 0.0]])
    t, pts = c.closest_point(q)
    expect = q[:, :2] / np.linalg.norm(q[:, :2], axis=1)[:, None]
    np.testing.assert_allclose(pts[:, :2], expect, atol=1e-10)
    np.testing.assert_allclose(c.evaluate(t), pts, atol=1e-12)
    u = np.array([0.1, 0.3333, 0.61, 0.97])
    t2, _ = c.closest_point(c.evaluate(u))
    np.testing.assert_allclose(t2, u, atol=1e-10)


def test_fit_curve_matches_geomdl_least_squares(scene):
    s = np.linspace(0, 3 * np.pi, 60)
    pts = np.column_stack([np.cos(s), np.sin(s), 0.2 * s])
    fit = scene.plugins.bspline.fit_curve(pts, degree=3, count=12)
    assert isinstance(fit, of.BSplineCurve) and fit.n_control_points == 12
    ref = fitting.approximate_curve(pts.tolist(), 3, ctrlpts_size=12)
    np.testing.assert_allclose(np.asarray(fit.knots), ref.knotvector, atol=1e-12)
    np.testing.assert_allclose(np.asarray(fit.control_points), np.array(ref.ctrlpts), atol=1e-9)
    _, near = fit.closest_point(pts)
    assert np.linalg.norm(near - pts, axis=1).max() < 0.01


def bicubic(rng, nu=7, nv=6, rational=False):
    P = np.zeros((nu, nv, 3))
    P[..., 0], P[..., 1] = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    P[..., 2] = rng.uniform(-1, 1, (nu, nv))
    w = rng.uniform(0.5, 2, (nu, nv)) if rational else None
    return of.BSplineSurface(degree=(3, 2), control_points=P, weights=w)


@pytest.mark.parametrize("rational", [False, True])
def test_surface_matches_geomdl(rational):
    rng = np.random.default_rng(5)
    s = bicubic(rng, rational=rational)
    g = NURBS.Surface() if rational else BSpline.Surface()
    g.degree_u, g.degree_v = s.degree
    g.ctrlpts_size_u, g.ctrlpts_size_v = s.control_net_shape
    P = np.asarray(s.control_points).reshape(-1, 3)
    if rational:
        w = np.asarray(s.weights).reshape(-1)
        g.ctrlptsw = np.column_stack([P * w[:, None], w]).tolist()
    else:
        g.ctrlpts = P.tolist()
    g.knotvector_u, g.knotvector_v = np.asarray(s.knots_u).tolist(), np.asarray(s.knots_v).tolist()
    u, v = np.linspace(0, 1, 23), np.linspace(0, 1, 17)
    grid = s.evaluate_grid(u, v)
    ref = np.array([[g.evaluate_single((a, b)) for b in v] for a in u])
    np.testing.assert_allclose(grid, ref, atol=1e-12)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    np.testing.assert_allclose(s.evaluate(uu, vv), grid, atol=1e-13)
    d = s.derivatives(np.array([0.3, 0.8]), np.array([0.6, 0.1]), order=1)
    for k, (a, b) in enumerate([(0.3, 0.6), (0.8, 0.1)]):
        np.testing.assert_allclose(d[k], np.array(g.derivatives(a, b, order=1)), atol=1e-9)
    n = s.normals(np.array([0.3]), np.array([0.6]))[0]
    cross = np.cross(d[0, 1, 0], d[0, 0, 1])
    np.testing.assert_allclose(n, cross / np.linalg.norm(cross), atol=1e-12)
    uv, near = s.closest_point(s.evaluate(np.array([0.42]), np.array([0.57])) + 1e-3 * n)
    np.testing.assert_allclose(uv[0], [0.42, 0.57], atol=1e-3)


def test_surface_edits_keep_the_surface(scene):
    s = scene.add(bicubic(np.random.default_rng(8), rational=True))
    u, v = np.linspace(0, 1, 101), np.linspace(0, 1, 101)
    before = s.evaluate_grid(u, v)
    scene.plugins.bspline.insert_knot(s, u=0.3, times=2, direction="v")
    scene.plugins.bspline.elevate_degree(s, times=1)
    scene.plugins.bspline.refine(s, segments=2, direction="u")
    assert s.degree == (4, 3)
    assert np.abs(s.evaluate_grid(u, v) - before).max() <= 1e-12


def test_views_are_the_objects_storage_and_survive_edits(scene):
    c = scene.add(circle())
    P = c.control_points
    P[1, 0] = 2.0
    c.update(of.Update.GEOMETRY)
    assert c.evaluate(0.125)[0] > 1.0
    old = c.knots
    scene.plugins.bspline.insert_knot(c, u=0.1)
    assert old.shape == (12,) and c.knots.shape == (13,)  # the old view keeps the old array alive
    assert float(old.sum()) == pytest.approx(6.0)
    c.selection.control_points[[0, 3]] = True
    assert np.flatnonzero(c.selection.control_points).tolist() == [0, 3]
    c.selection.parameters = [0.2, 0.7]
    np.testing.assert_array_equal(c.selection.parameters, [0.2, 0.7])
    with pytest.raises(ValueError, match="outside the domain"):
        c.selection.parameters = [1.5]


def test_bad_input_names_what_and_leaves_the_object(scene):
    P = np.zeros((4, 3))
    with pytest.raises(ValueError, match="non-decreasing"):
        of.BSplineCurve(degree=3, control_points=P, knots=[0, 0, 0, 0, 1, 0.5, 1, 1])
    with pytest.raises(ValueError, match="n \\+ p \\+ 1 = 8"):
        of.BSplineCurve(degree=3, control_points=P, knots=[0, 0, 0, 1, 1, 1, 1])
    with pytest.raises(ValueError, match="weights\\[2\\]"):
        of.BSplineCurve(degree=3, control_points=P, weights=[1, 1, -1, 1])
    with pytest.raises(ValueError, match="degree must be at least 1"):
        of.BSplineCurve(degree=0, control_points=P)
    with pytest.raises(ValueError, match="at least 5 control points"):
        of.BSplineCurve(degree=4, control_points=P)
    with pytest.raises(ValueError, match="shape \\(n, 3\\)"):
        of.BSplineCurve(degree=1, control_points=np.zeros((4, 4)))
    with pytest.raises(ValueError, match="knots_v"):
        of.BSplineSurface(degree=2, control_points=np.zeros((3, 3, 3)), knots=([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]))
    c = scene.add(circle())
    knots, points = np.array(c.knots), np.array(c.control_points)
    with pytest.raises(ValueError, match="outside the domain"):
        c.evaluate([0.5, 1.5])
    with pytest.raises(ValueError, match="multiplicity 2"):
        scene.plugins.bspline.insert_knot(c, u=0.25)
    with pytest.raises(ValueError, match="outside the domain"):
        scene.plugins.bspline.insert_knot(c, u=2.0)
    with pytest.raises(ValueError, match="index 9 is outside"):
        scene.plugins.bspline.move_control_point(c, index=9, position=[0, 0, 0])
    with pytest.raises(ValueError, match="weights\\[0\\]"):
        scene.plugins.bspline.move_control_point(c, index=0, position=[0, 0, 0], weight=-1.0)
    np.testing.assert_array_equal(c.knots, knots)
    np.testing.assert_array_equal(c.control_points, points)
    with pytest.raises(ValueError):  # the failed calls left nothing to undo
        scene.undo(c)

"""Selection on B-splines through their Selector hook, against brute force:
control points and knot markers by numpy projection, points on the curve
or surface by the parameter whose geomdl-evaluated point is nearest the
click's ray (dense sampling), in embedding and in parameter space; the
recorded selections replay.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_bspline import geomdl_curve
from test_bspline_render import dome, geomdl_surface, top_view, wave
from test_python_type import in_polygon, project

pytest.importorskip("geomdl")


def click_ray(view, xy):
    """World-space origin and unit direction of the ray through window point xy."""
    inv = np.linalg.inv(np.asarray(view.projection_matrix) @ np.asarray(view.view_matrix))
    ndc = np.array([2 * xy[0] / view.width - 1, 1 - 2 * xy[1] / view.height])
    a, b = (inv @ np.array([*ndc, z, 1.0]) for z in (-1.0, 1.0))
    a, b = a[:3] / a[3], b[:3] / b[3]
    return a, (b - a) / np.linalg.norm(b - a)


def ray_distance(origin, direction, pts):
    q = pts - origin
    return np.linalg.norm(q - np.outer(q @ direction, direction), axis=1)


@pytest.fixture
def curve_setup(scene):
    c = scene.add(wave())
    return scene, c, top_view(scene, "wireframe")


def test_selectors_offer_the_primitives():
    sel = of.Scene.selectors()
    assert set(sel["BSplineCurve"]) == {"control_point", "knot", "point", "parameter"}
    assert set(sel["BSplineSurface"]) == {"control_point", "knot_u", "knot_v", "point", "parameter"}
    assert sel["BSplineCurve"]["control_point"] == ["toggle", "sphere", "volume_lasso"]


def test_control_points_toggle_lasso_sphere_match_brute_force(curve_setup):
    scene, c, view = curve_setup
    P = np.asarray(c.control_points)
    win = project(view, P)
    scene.select(c, "toggle", "control_point", view=view, point=tuple(win[3] + (1.2, -0.7)), mode="toggle")
    assert np.flatnonzero(c.selection.control_points).tolist() == [3]
    scene.select(c, "toggle", "control_point", view=view, point=tuple(win[3]), mode="toggle")
    assert not c.selection.control_points.any()
    assert len(scene.select(c, "toggle", "control_point", view=view, point=(2, 2))) == 0  # nothing near
    polygon = [(0, 0), (85, 0), (85, 120), (0, 120)]
    got = scene.select(c, "volume_lasso", "control_point", view=view, polygon=polygon)
    np.testing.assert_array_equal(got, np.flatnonzero(in_polygon(polygon, win)))
    c.selection.control_points = np.zeros(len(P), dtype=bool)
    got = scene.select(c, "sphere", "control_point", view=view, point=tuple(win[3]), radius=0.55)
    np.testing.assert_array_equal(got, np.flatnonzero(np.linalg.norm(P - P[3], axis=1) <= 0.55))
    np.testing.assert_array_equal(np.flatnonzero(c.selection.control_points), got)


def test_knots_are_picked_at_their_markers(curve_setup):
    scene, c, view = curve_setup
    U = np.asarray(c.knots)
    marks = project(view, np.array(geomdl_curve(c).evaluate_list(U.tolist())))
    got = scene.select(c, "toggle", "knot", view=view, point=tuple(marks[4] + (0.5, 0.5)))
    assert got.tolist() == [4] and np.flatnonzero(c.selection.knots).tolist() == [4]
    polygon = [(0, 0), (80, 0), (80, 120), (0, 120)]
    got = scene.select(c, "volume_lasso", "knot", view=view, polygon=polygon)
    np.testing.assert_array_equal(got, np.flatnonzero(in_polygon(polygon, marks)))


def test_parameter_pick_is_the_parameter_nearest_the_click_ray(curve_setup):
    scene, c, view = curve_setup
    g = geomdl_curve(c)
    t = np.linspace(0, 1, 200001)
    ref = np.array(g.evaluate_list(t.tolist()))
    for t0 in (0.13, 0.42, 0.77):
        xy = project(view, np.array(g.evaluate_single(t0))[None])[0] + (0.8, -1.1)
        o, d = click_ray(view, xy)
        dist = ray_distance(o, d, ref)
        got = scene.select(c, "toggle", "parameter", view=view, point=tuple(xy))
        assert got.shape == (1,)
        mine = ray_distance(o, d, np.array(g.evaluate_single(float(got[0])))[None])[0]
        assert mine <= dist.min() + 1e-9
        assert abs(got[0] - t[np.argmin(dist)]) <= 1e-4
    assert len(c.selection.parameters) == 3
    # Toggling the same pick again removes it.
    scene.select(c, "toggle", "parameter", view=view, point=tuple(xy), mode="toggle")
    assert len(c.selection.parameters) == 2


def test_sphere_in_embedding_and_in_parameter_space(curve_setup):
    scene, c, view = curve_setup
    g = geomdl_curve(c)
    xy = project(view, np.array(g.evaluate_single(0.42))[None])[0]
    emb = scene.select(c, "sphere", "point", view=view, point=tuple(xy), radius=0.2)
    centre = np.array(g.evaluate_single(float(emb[0])))
    pts = np.array(g.evaluate_list(emb.tolist()))
    assert len(emb) > 5 and np.linalg.norm(pts - centre, axis=1).max() <= 0.2 + 1e-12
    par = scene.select(c, "sphere", "parameter", view=view, point=tuple(xy), radius=0.05)
    assert np.abs(par - par[0]).max() <= 0.05 + 1e-12 and par.min() < par[0] - 0.03 and par.max() > par[0] + 0.03
    assert set(np.round(c.selection.parameters, 15)) == set(np.round(np.concatenate([emb, par]), 15))


def test_lasso_of_points_on_the_curve(curve_setup):
    scene, c, view = curve_setup
    polygon = [(0, 0), (60, 0), (60, 120), (0, 120)]
    got = scene.select(c, "volume_lasso", "point", view=view, polygon=polygon)
    win = project(view, np.array(geomdl_curve(c).evaluate_list(got.tolist())))
    assert len(got) > 10 and in_polygon(polygon, win).all()
    # Points of the curve outside the lasso are not chosen: the chosen parameters span the inside.
    t = np.linspace(0, 1, 5001)
    inside = in_polygon(polygon, project(view, np.array(geomdl_curve(c).evaluate_list(t.tolist()))))
    assert abs(got.max() - t[inside].max()) < 0.02 and abs(got.min() - t[inside].min()) < 0.02


def test_surface_parameter_pick_and_knots(scene):
    s = scene.add(dome())
    view = top_view(scene, "smooth")
    g = geomdl_surface(s)
    g.sample_size = 400
    uv = np.stack(np.meshgrid(np.linspace(0, 1, 400), np.linspace(0, 1, 400), indexing="ij"), -1).reshape(-1, 2)
    ref = np.array(g.evalpts)
    xy = (70.3, 52.6)
    o, d = click_ray(view, xy)
    dist = ray_distance(o, d, ref)
    got = scene.select(s, "toggle", "parameter", view=view, point=xy)
    assert got.shape == (1, 2)
    mine = ray_distance(o, d, np.array(g.evaluate_single(tuple(got[0])))[None])[0]
    assert mine <= dist.min() + 1e-9 and np.abs(got[0] - uv[np.argmin(dist)]).max() <= 3e-3
    np.testing.assert_array_equal(s.selection.parameters, got)
    # u knot markers lie on the v = 0 boundary, v knot markers on u = 0.
    U = np.asarray(s.knots_u)
    marks = project(view, np.array([g.evaluate_single((float(u), 0.0)) for u in U]))
    assert scene.select(s, "toggle", "knot_u", view=view, point=tuple(marks[-1])).tolist() == [len(U) - 4]


def test_parameter_selections_replay_bit_for_bit(curve_setup):
    scene, c, view = curve_setup
    xy = project(view, np.array(geomdl_curve(c).evaluate_single(0.3))[None])[0]
    scene.select(c, "toggle", "parameter", view=view, point=tuple(xy))
    scene.select(c, "sphere", "point", view=view, point=tuple(xy), radius=0.1)
    scene.select(c, "toggle", "control_point", view=view, point=tuple(project(view, np.asarray(c.control_points))[2]))
    assert any("select_parameters(" in line for line in scene.script_log())
    replayed = of.Scene()
    mapping = replayed.replay(scene.script_log())
    copy = replayed.object(mapping[c.id])
    assert np.asarray(copy.selection.parameters).tobytes() == np.asarray(c.selection.parameters).tobytes()
    np.testing.assert_array_equal(copy.selection.control_points, c.selection.control_points)


def test_bad_parameter_selections_are_refused(curve_setup):
    scene, c, view = curve_setup
    with pytest.raises(ValueError, match="values must be float64"):
        scene.plugins.bspline.select_parameters(c, np.zeros((2, 2)))
    with pytest.raises(ValueError):
        scene.plugins.bspline.select_parameters(c, np.array([1.5]))
    assert len(c.selection.parameters) == 0
    with pytest.raises(ValueError, match="no primitive type 'face'"):
        scene.select(c, "toggle", "face", view=view, point=(3, 3))

"""A data type defined wholly in Python: the Polyline of plugins_py/polyline.py.

It is registered through of.register_type only (no C++ for it) and must be
drawn, picked, lasso-selected, undone, described, encoded and replayed like
the built-in types. References are computed here, independently: the
projection from the camera matrices in numpy, an even-odd point-in-polygon,
and the pixels a segment passes through.
"""
from __future__ import annotations

import logging

import numpy as np
import pytest

import openflipper as of
from openflipper import _core

W, H = 160, 120
BG = 255
LINE_RGB = np.round(np.array([0.10, 0.20, 0.60]) * 255)
RED_RGB = np.round(np.array([1.00, 0.10, 0.10]) * 255)


def zigzag(n=9):
    x = np.linspace(-0.8, 0.8, n)
    y = np.where(np.arange(n) % 2 == 0, -0.45, 0.4) + 0.03 * np.arange(n)
    points = np.stack([x, y, 0.1 * np.sin(np.arange(n))], axis=1)
    segments = np.stack([np.arange(n - 1), np.arange(1, n)], axis=1)
    return points, segments


@pytest.fixture
def polyline():
    return of.object_type("Polyline")


@pytest.fixture
def setup(scene, polyline):
    points, segments = zigzag()
    line = scene.add(polyline(points=points, segments=segments, name="zigzag"))
    view = scene.view(W, H)
    view.camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0))
    view.camera.orthographic()
    view.draw_mode = "wireframe"
    return scene, line, view


def project(view, points):
    """Window coordinates (x right, y down, pixel centers at +0.5) from the view's matrices."""
    P = np.asarray(view.projection_matrix) @ np.asarray(view.view_matrix)
    h = np.c_[points, np.ones(len(points))] @ P.T
    ndc = h[:, :3] / h[:, 3:4]
    return np.stack([(ndc[:, 0] + 1) * 0.5 * view.width, (1 - ndc[:, 1]) * 0.5 * view.height], axis=1)


def segment_distance(q, a, b):
    """Distance of each point of q (k, 2) to the segment a-b."""
    d = b - a
    t = np.clip(((q - a) @ d) / max(d @ d, 1e-300), 0, 1)
    return np.linalg.norm(a + t[:, None] * d - q, axis=1)


def in_polygon(poly, pts):
    """Even-odd rule, brute force over the edges."""
    inside = np.zeros(len(pts), dtype=bool)
    x, y = pts[:, 0], pts[:, 1]
    for i in range(len(poly)):
        (x0, y0), (x1, y1) = poly[i], poly[i - 1]
        crosses = (y0 > y) != (y1 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = (x1 - x0) * (y - y0) / (y1 - y0) + x0
        inside ^= crosses & (x < xc)
    return inside


def test_the_type_comes_from_the_python_plugin_with_every_hook(polyline):
    assert "Polyline" in _core.type_names()
    info = polyline.info()
    assert set(info["hooks"]) == {"create", "info", "encode", "decode", "arrays", "assign_array", "node", "gpu", "selector"}
    assert info["draw_modes"] == ["wireframe", "points"]
    assert of.Scene.selectors()["Polyline"] == {"segment": ["toggle", "surface_lasso", "volume_lasso", "sphere"],
                                                "vertex": ["toggle", "surface_lasso", "volume_lasso", "sphere"]}
    assert "polyline" in of.plugins.names()


def test_rendering_matches_an_independent_rasterization_of_the_segments(setup):
    scene, line, view = setup
    img = view.snapshot()
    lit = np.any(img[..., :3] != BG, axis=-1)
    win = project(view, line.points)
    ys, xs = np.nonzero(lit)
    centers = np.stack([xs + 0.5, ys + 0.5], axis=1)
    dist = np.min([segment_distance(centers, win[a], win[b]) for a, b in line.segments], axis=0)
    # Tolerances: a 1-pixel line lights pixels whose centers lie within 1 px of the segment (the
    # rasterizer's diamond rule picks one pixel per step along the major axis) ...
    assert dist.max() <= 1.0, f"a lit pixel lies {dist.max():.2f} px from every segment"
    # ... every point along each segment has a lit pixel within 1 px (Chebyshev) ...
    missing = 0
    for a, b in line.segments:
        p, q = win[a], win[b]
        steps = int(np.ceil(np.abs(q - p).max()))
        for t in np.linspace(0, 1, steps + 1)[1:-1]:
            c = np.floor(p + t * (q - p)).astype(int)
            window = lit[max(c[1] - 1, 0):c[1] + 2, max(c[0] - 1, 0):c[0] + 2]
            missing += not window.any()
    assert missing == 0
    # ... and the count of lit pixels is the segments' major-axis lengths, within 5%.
    expected = sum(np.abs(win[b] - win[a]).max() for a, b in line.segments)
    assert abs(lit.sum() - expected) <= 0.05 * expected + len(line.segments)
    # Unselected lines are drawn in the type's line color (unlit, no multisampling: exact up to rounding).
    np.testing.assert_allclose(img[lit][:, :3], np.broadcast_to(LINE_RGB, (lit.sum(), 3)), atol=1)


def test_selected_vertices_show_in_red_next_to_them_only(setup):
    scene, line, view = setup
    line.selection.vertices = np.arange(len(line.points)) == 4
    img = view.snapshot()
    red = np.all(np.abs(img[..., :3].astype(int) - RED_RGB) <= 2, axis=-1)
    assert red.sum() > 0
    ys, xs = np.nonzero(red)
    near = np.linalg.norm(np.stack([xs + 0.5, ys + 0.5], axis=1) - project(view, line.points[4:5]), axis=1)
    assert near.min() <= 1.5
    # colors interpolate along the two segments at vertex 4: nothing red beyond them
    win = project(view, line.points)
    on_34_or_45 = np.minimum(segment_distance(np.stack([xs + 0.5, ys + 0.5], 1), win[3], win[4]),
                             segment_distance(np.stack([xs + 0.5, ys + 0.5], 1), win[4], win[5]))
    assert on_34_or_45.max() <= 1.0


def test_points_mode_draws_the_vertices(setup):
    scene, line, view = setup
    view.draw_mode = "points"
    lit = np.any(view.snapshot()[..., :3] != BG, axis=-1)
    win = project(view, line.points)
    ys, xs = np.nonzero(lit)
    d = np.linalg.norm(np.stack([xs + 0.5, ys + 0.5], 1)[:, None, :] - win[None], axis=2).min(axis=1)
    assert d.max() <= 3.0  # round points of 4 px
    for x, y in win:
        assert lit[int(y), int(x)]


def test_a_draw_mode_the_type_lacks_warns_once_and_draws_its_own(scene, caplog):
    name = "WarnOnceLine"
    t = of.register_type(name, arrays={"points": ("float64", (3,)), "segments": ("int32", (2,))},
                         geometry=lambda o: {"points": o.points, "lines": o.segments}, draw_modes=["wireframe"])
    try:
        points, segments = zigzag()
        scene.add(t(points=points, segments=segments))
        v = scene.view(W, H)
        v.draw_mode = "wireframe"
        wire = v.snapshot()
        v.draw_mode = "smooth"
        with caplog.at_level(logging.WARNING, logger="openflipper"):
            smooth = v.snapshot()
            v.snapshot()
        np.testing.assert_array_equal(smooth, wire)
        notes = [r.getMessage() for r in caplog.records if name in r.getMessage()]
        assert notes == [f"{name} has no draw mode 'smooth' (has: wireframe); its objects draw wireframe instead"]
    finally:
        t.unregister()


def test_pick_a_vertex_and_a_segment(setup):
    scene, line, view = setup
    win = project(view, line.points)
    click = win[4] + (0.6, -0.4)
    hit = view.pick(*click)
    assert hit is not None and hit.object is line
    assert hit.vertex == 4 and hit.elements["vertex"] == 4
    assert hit.elements["segment"] in (3, 4)  # the segments through vertex 4 pass nearer still
    # the hit point is the nearest point of what is drawn: on one of those segments, under the click
    assert np.linalg.norm(project(view, np.array([hit.point]))[0] - click) <= 0.75
    assert min(segment_distance(project(view, np.array([hit.point])), win[a], win[b])[0] for a, b in ((3, 4), (4, 5))) < 1e-6
    # 2 px off the middle of segment 6, perpendicular to it
    a, b = win[6], win[7]
    n = np.array([-(b - a)[1], (b - a)[0]]) / np.linalg.norm(b - a)
    m = 0.5 * (a + b) + 2 * n
    hit = view.pick(*m)
    assert hit.elements == {"segment": 6}
    assert hit.vertex == -1  # the vertices are farther than the pick radius
    np.testing.assert_allclose(hit.point, 0.5 * (line.points[6] + line.points[7]), atol=0.02)
    assert view.pick(2.0, 2.0) is None
    # toggle selects the picked element, a second toggle deselects it
    scene.select(line, "toggle", "segment", view=view, point=tuple(m), mode="toggle")
    assert np.flatnonzero(line.selection.segments).tolist() == [6]
    assert "selection.toggle_elements(" in scene.script_log()[-1] and "'segment'" in scene.script_log()[-1]
    scene.select(line, "toggle", "segment", view=view, point=tuple(m), mode="toggle")
    assert not line.selection.segments.any()


@pytest.mark.parametrize("metaphor", ["volume_lasso", "surface_lasso"])
@pytest.mark.parametrize("primitive", ["vertex", "segment"])
def test_lasso_selects_what_a_brute_force_point_in_polygon_finds(setup, metaphor, primitive):
    scene, line, view = setup
    polygon = np.array([(10, 10), (90, 20), (70, 110), (40, 50), (15, 100)], dtype=float)  # concave
    got = scene.select(line, metaphor, primitive, view=view, polygon=polygon)
    reps = line.points if primitive == "vertex" else line.points[line.segments].mean(axis=1)
    want = np.flatnonzero(in_polygon(polygon, project(view, reps)))
    assert 0 < len(want) < len(reps)
    np.testing.assert_array_equal(got, want)
    mask = line.selection.vertices if primitive == "vertex" else line.selection.segments
    np.testing.assert_array_equal(np.flatnonzero(mask), want)


def test_sphere_selects_the_vertices_within_the_radius_of_the_picked_point(setup):
    scene, line, view = setup
    win = project(view, line.points)
    got = scene.select(line, "sphere", "vertex", view=view, point=tuple(win[4]), radius=0.45)
    want = np.flatnonzero(np.linalg.norm(line.points - line.points[4], axis=1) <= 0.45)
    np.testing.assert_array_equal(got, want)
    assert 1 < len(want) < len(line.points)


def test_an_edit_is_undone_and_redone_bit_for_bit(setup):
    scene, line, view = setup
    view_of_points = line.points  # held across undo and redo: the object's own storage
    before = line.points.copy()
    scene.plugins.polyline.smooth(line, iterations=3)
    after = line.points.copy()
    assert not np.array_equal(after, before)
    scene.undo(line)
    assert line.points.tobytes() == before.tobytes()
    assert view_of_points.tobytes() == before.tobytes()
    scene.redo(line)
    assert line.points.tobytes() == after.tobytes()
    assert view_of_points.tobytes() == after.tobytes()
    assert scene.undo_description(line) == "polyline.smooth"


def test_info_describes_the_object_with_ints_as_ints(setup):
    scene, line, view = setup
    line.selection.segments = np.arange(len(line.segments)) < 3
    info = line.info()
    p, s = line.points, line.segments
    assert info == {"vertices": 9, "segments": 8, "length": pytest.approx(np.linalg.norm(p[s[:, 1]] - p[s[:, 0]], axis=1).sum()),
                    "selected_vertices": 0, "selected_segments": 3}
    assert type(info["vertices"]) is int


def test_encode_decode_round_trip_is_bit_exact(polyline):
    points, segments = zigzag()
    points[0] = [np.nan, -0.0, 5e-324]
    line = polyline(points=points, segments=segments)
    line.selection.vertices = np.arange(9) % 3 == 0
    encoded = _core._type_encode(line)
    assert encoded["type"] == "Polyline" and set(encoded["arrays"]) == set(line.array_names)
    back = of.decode_object(encoded["type"], encoded["arrays"], encoded["attributes"])
    assert type(back) is of.ArrayObject and back.type_name == "Polyline"
    for name in line.array_names:
        a, b = line.array(name), back.array(name)
        assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes(), name
    again = _core._type_encode(back)
    assert all(again["arrays"][k].tobytes() == v.tobytes() for k, v in encoded["arrays"].items())
    with pytest.raises(ValueError, match="Polyline array 'segments' must be int32"):
        of.decode_object("Polyline", {"segments": np.zeros((2, 3), dtype=np.int32)})


def test_the_recorder_replays_the_session_bit_for_bit(setup, polyline):
    """Added, lasso-selected, written through a view (announced and not), smoothed, undone and
    redone, regrown: the script log and the commands' JSON both rebuild every array exactly."""
    scene, line, view = setup
    scene.select(line, "volume_lasso", "segment", view=view, polygon=[(0, 0), (80, 0), (80, 120), (0, 120)])
    scene.select(line, "toggle", "vertex", view=view, point=tuple(project(view, line.points)[4] + (0.6, -0.4)))
    assert line.selection.vertices[4]
    line.points[2] += (0.0, 0.125, 0.0)
    line.update(of.Update.GEOMETRY)
    scene.plugins.polyline.smooth(line, iterations=2)
    scene.undo(line)
    scene.redo(line)
    line.points[5] *= 1.0 / 3.0  # written through the view, never announced: recorded as a write
    circle = scene.plugins.polyline.circle(n=12, radius=0.5)
    circle.set_array("segments", circle.segments[:-1])  # a new row count (the circle opened)
    circle.set_array("selection.segments", np.ones(11, dtype=bool))
    ops = [c.op for c in scene.commands()]
    assert {"add", "call", "update", "undo", "redo", "write", "set_array"} <= set(ops), ops
    assert any("select_elements(" in text and "'segment'" in text for text in scene.script_log())
    json_lines = "\n".join(c.to_json_text() for c in scene.commands())
    for source in (scene.script_log(), json_lines):
        replayed = of.Scene()
        mapping = replayed.replay(source)
        for original in (line, circle):
            copy = replayed.object(mapping[original.id])
            assert copy.type_name == "Polyline" and copy.name == original.name
            assert copy.array_names == original.array_names
            for name in original.array_names:
                a, b = original.array(name), copy.array(name)
                assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes(), name
    assert len(circle.segments) == 11 and circle.selection.segments.all()


def test_misuse_is_refused_with_clear_errors(scene, polyline):
    points, segments = zigzag()
    line = polyline(points=points, segments=segments)
    with pytest.raises(TypeError, match="Polyline array 'segments' holds int32"):
        line.set_array("segments", segments + 0.5)
    with pytest.raises(ValueError, match="has no array 'normals'"):
        line.set_array("normals", points)
    with pytest.raises(ValueError, match=r"'points' must be float64 \(n, 3\)"):
        line.set_array("points", points[:, :2])
    with pytest.raises(ValueError, match="Polyline has no array 'colors'"):
        polyline(points=points, colors=points)
    with pytest.raises(AttributeError, match="no attribute 'normals'"):
        line.normals
    with pytest.raises(_core.PluginError, match="already registered"):
        of.register_type("Polyline", arrays={"points": ("float64", (3,))})
    with pytest.raises(ValueError, match="unknown draw mode 'glow'"):
        of.register_type("GlowLine", arrays={"points": ("float64", (3,))}, draw_modes=["glow"])
    assert "GlowLine" not in _core.type_names()
    # a segment past the points: refused when drawn, naming the type and array; nothing crashes
    line.segments[0] = (0, 99)
    scene.add(line)
    with pytest.raises(IndexError, match="Polyline geometry: 'lines' refers to point 99 of 9"):
        scene.snapshot(W, H, draw_mode="wireframe")
    with pytest.raises(IndexError, match="'segments' row 0 refers to point 99 of 9"):
        scene.select(line, "volume_lasso", "segment", view=scene.view(W, H), polygon=[(0, 0), (W, 0), (W, H)])


def test_failing_hooks_raise_naming_the_type_and_the_hook(scene):
    def geometry(obj):
        raise RuntimeError("no geometry today")

    t = of.register_type("FailingType", arrays={"points": ("float64", (3,))}, geometry=geometry,
                         info=lambda obj: {"corners": [1, 2]})
    try:
        obj = scene.add(t(points=np.eye(3)))
        with pytest.raises(ValueError, match="^FailingType geometry hook failed: RuntimeError: no geometry today$"):
            scene.snapshot(W, H)
        with pytest.raises(ValueError, match="FailingType info hook failed: dict value 'corners' is a list"):
            obj.info()
    finally:
        t.unregister()

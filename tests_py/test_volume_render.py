"""Volume meshes drawn and selected through their type hooks (node, GPU
geometry, selector). References are computed here, independently: the
boundary by numpy face hashing, a numpy rasterization of its projection,
the camera's projection of representative points, an even-odd point in
polygon, and the cubes' known geometry."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_python_type import project, segment_distance  # window coordinates from the view's matrices (numpy)

W, H = 160, 120
BG = 255


def hex_grid(n: int, offset=(0.0, 0.0, 0.0)):
    g = np.arange(n + 1) / n
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1) + np.asarray(offset)
    idx = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)  # noqa: E731
    cells = [[idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
              idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]
             for k in range(n) for j in range(n) for i in range(n)]
    return points, np.array(cells)


def ortho_view(scene, eye, center=(0.5, 0.5, 0.5), up=(0, 1, 0), mode="flat"):
    view = scene.view(W, H)
    view.camera.look_at(eye, center, up)
    view.camera.orthographic()
    view.draw_mode = mode
    return view


def rasterize(view, points, triangles):
    """Pixels whose centers a projected triangle covers (numpy, edge functions)."""
    win = project(view, points)
    ys, xs = np.mgrid[0:view.height, 0:view.width]
    c = np.stack([xs.ravel() + 0.5, ys.ravel() + 0.5], axis=1)
    covered = np.zeros(len(c), bool)
    for a, b, d in win[np.asarray(triangles)]:
        lo, hi = np.minimum(np.minimum(a, b), d), np.maximum(np.maximum(a, b), d)
        near = np.all((c >= lo - 1) & (c <= hi + 1), axis=1)
        q = c[near]
        e = [(q - p) @ np.array([-(r - p)[1], (r - p)[0]]) for p, r in ((a, b), (b, d), (d, a))]
        covered[np.flatnonzero(near)[(np.all([x >= 0 for x in e], 0) | np.all([x <= 0 for x in e], 0))]] = True
    return covered.reshape(view.height, view.width)


def tet_boundary(cells):
    """Faces of exactly one tet, by sorted vertex triples (numpy face hashing)."""
    faces = np.concatenate([cells[:, [1, 2, 3]], cells[:, [0, 2, 3]], cells[:, [0, 1, 3]], cells[:, [0, 1, 2]]])
    keys, counts = np.unique(np.sort(faces, axis=1), axis=0, return_counts=True)
    return keys[counts == 1]


def lit(img):
    return np.any(img[..., :3] != BG, axis=-1)


@pytest.fixture
def grid(scene):
    points, cells = hex_grid(2)
    vm = scene.add(of.HexahedralMesh.from_arrays(points, cells))
    return scene, vm, ortho_view(scene, (0.5, 0.5, 5))


def test_the_type_draws_and_selects_through_its_hooks(grid):
    info = of._core._type_info("HexahedralMesh")
    assert {"node", "gpu", "selector"} <= set(info["hooks"])
    assert {"cells_shrunk", "cells_colored", "flat", "wireframe"} <= set(info["draw_modes"])
    sel = of.Scene.selectors()
    for t in ("VolumeMesh", "TetrahedralMesh", "HexahedralMesh"):
        assert set(sel[t]) == {"vertex", "edge", "face", "cell"}
        assert "component" in sel[t]["cell"] and "surface_lasso" in sel[t]["vertex"]
    assert {"cells_shrunk", "cells_colored"} <= set(of._core.draw_mode_names())


def test_the_bunny_renders_as_an_independent_rasterization_of_its_boundary(scene, data_dir):
    vm = scene.load(data_dir / "volume" / "bunny_tet.mesh")
    view = scene.view(W, H)
    view.camera.orthographic()
    for mode in ("flat", "smooth", "cells_shrunk"):
        view.draw_mode = mode
        got = lit(view.snapshot())
        want = rasterize(view, vm.points, tet_boundary(np.asarray(vm.cells)))
        # Shrunk cells leave gaps inside, never draw outside the silhouette.
        outside = (got & ~want).sum()
        assert outside <= 0.02 * want.sum(), (mode, outside)
        if mode != "cells_shrunk":
            assert (want & ~got).sum() <= 0.02 * want.sum(), mode
        else:
            assert 0.3 * want.sum() < got.sum() < want.sum()


def test_wireframe_draws_the_boundary_outlines_only(grid):
    scene, vm, view = grid
    view.draw_mode = "wireframe"
    got = lit(view.snapshot())
    win = project(view, vm.points)
    # Seen from above, the outlines are the lines x, y in {0, 0.5, 1}: every lit pixel lies within a pixel of one.
    ys, xs = np.nonzero(got)
    gx = np.interp([0, 0.5, 1], [0, 1], [win[:, 0].min(), win[:, 0].max()])
    gy = np.interp([0, 0.5, 1], [0, 1], [win[:, 1].max(), win[:, 1].min()])
    d = np.minimum(np.abs(xs[:, None] + 0.5 - gx).min(1), np.abs(ys[:, None] + 0.5 - gy).min(1))
    assert got.sum() > 0 and d.max() <= 1.0


def test_shrunk_cells_are_scaled_about_their_centroids(grid):
    scene, vm, view = grid
    view.draw_mode = "cells_shrunk"
    got = lit(view.snapshot())
    points, cells = vm.points, np.asarray(vm.cells)
    centroid = points[cells].mean(axis=1)
    shrunk = (centroid[:, None, :] + 0.75 * (points[cells] - centroid[:, None, :])).reshape(-1, 3)
    quads = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    tris = np.concatenate([quads + 8 * c for c in range(len(cells))])
    want = rasterize(view, shrunk, tris)
    assert (got ^ want).sum() <= 0.06 * want.sum()
    # the gap between the cells (the cube's center lines) is empty, the full cube is not
    c = project(view, np.array([[0.5, 0.5, 1.0]]))[0].astype(int)
    assert not got[c[1], c[0]]
    view.draw_mode = "flat"
    assert lit(view.snapshot())[c[1], c[0]]


def test_a_cut_removes_cells_in_front_and_shows_the_cut_ones(scene):
    points, cells = hex_grid(4)
    vm = scene.add(of.HexahedralMesh.from_arrays(points, cells))
    view = ortho_view(scene, (0.5, 0.5, 5))
    before = lit(view.snapshot())
    counts = scene.plugins.volume.cut(vm, plane=((0.4, 0, 0), (1, 0, 0)))
    assert counts == {"kept": 16, "cut": 16, "removed": 32}
    got = lit(view.snapshot())
    # kept and cut cells span x in [0, 0.5]: their top faces' projection
    top = np.array([[0, 0, 1], [0.5, 0, 1], [0.5, 1, 1], [0, 1, 1]], float)
    want = rasterize(view, top, [[0, 1, 2], [0, 2, 3]])
    assert (got ^ want).sum() <= 0.05 * want.sum()
    assert got.sum() < 0.6 * before.sum()
    # seen along -x the cut cells' open faces at x = 0.5 are drawn: the depth is that of the plane x = 0.5
    view.camera.look_at((5, 0.5, 0.5), (0.5, 0.5, 0.5), (0, 0, 1))
    _, depth = view.snapshot(depth=True)
    view.camera.look_at((5, 0.5, 0.5), (0.5, 0.5, 0.5), (0, 0, 1))
    scene.undo(vm)
    _, full = view.snapshot(depth=True)
    assert depth[H // 2, W // 2] > full[H // 2, W // 2]  # the cut face lies behind the boundary x = 1


def test_cells_colored_by_a_property_show_each_cell_in_its_color(grid):
    scene, vm, view = grid
    vm.properties.cells["value"] = np.arange(8, dtype=float)
    scene.plugins.volume.color_by_property(vm, property="value")
    colors = np.asarray(vm.cell_colors)[:, :3]
    view.draw_mode = "cells_colored"
    img = view.snapshot()[..., :3].astype(float)
    # the top layer (k = 1) is seen from above; flat light scales the colors alike for the whole layer
    top = np.arange(4, 8)
    centers = project(view, vm.points[np.asarray(vm.cells)[top]].mean(axis=1) + [0, 0, 0.25]).astype(int)
    seen = np.array([img[y, x] for x, y in centers]) / 255.0
    unit = lambda a: a / np.linalg.norm(a, axis=1, keepdims=True)  # noqa: E731
    cos = unit(seen) @ unit(colors).T
    assert np.array_equal(np.argmax(cos, axis=1), top)


def test_selected_cells_show_in_the_selection_color(grid):
    scene, vm, view = grid
    vm.selection.cells = np.arange(8) == 7
    img = view.snapshot()[..., :3].astype(int)
    red = (img[..., 0] > 150) & (img[..., 1] < 80) & (img[..., 2] < 80)
    ys, xs = np.nonzero(red)
    assert red.sum() > 0
    # cell 7 covers x, y in [0.5, 1] seen from above
    win = project(view, np.array([[0.5, 0.5, 1], [1, 1, 1]]))
    assert xs.min() >= win[:, 0].min() - 1 and xs.max() <= win[:, 0].max() + 1
    assert ys.min() >= win[:, 1].min() - 1 and ys.max() <= win[:, 1].max() + 1


@pytest.mark.parametrize("mode", ["flat", "wireframe", "cells_shrunk"])
def test_selected_edges_show_as_wide_lines_in_the_selection_color(grid, mode):
    scene, vm, view = grid
    view.draw_mode = mode
    edges = np.asarray(vm.edges)
    p = vm.points
    top = np.flatnonzero((p[edges[:, 0], 2] == 1) & (p[edges[:, 1], 2] == 1))  # edges on the top face, seen from above
    chosen = top[:2]
    red_of = lambda img: (img[..., 0] > 150) & (img[..., 1] < 80) & (img[..., 2] < 80)  # noqa: E731
    assert not red_of(view.snapshot()[..., :3].astype(int)).any()
    scene.plugins.selection.select_elements(vm, "edge", chosen.tolist())
    red = red_of(view.snapshot()[..., :3].astype(int))
    ys, xs = np.nonzero(red)
    q = np.stack([xs + 0.5, ys + 0.5], axis=1)
    ends = [project(view, p[edges[e]]) for e in chosen]
    near = np.min([segment_distance(q, a, b) for a, b in ends], axis=0)
    assert near.max() <= 2.5  # every red pixel lies on a selected edge (3 px wide lines)
    for a, b in ends:  # and each selected edge is drawn along its length
        assert (segment_distance(q, a, b) <= 1.0).sum() >= 0.8 * np.linalg.norm(b - a)
    scene.undo(vm)  # the selection is an undo step: the highlight goes with it
    assert not red_of(view.snapshot()[..., :3].astype(int)).any()


@pytest.fixture
def oblique(scene):
    points, cells = hex_grid(3)
    vm = scene.add(of.HexahedralMesh.from_arrays(points, cells))
    return scene, vm, ortho_view(scene, (3.5, 4.5, 5.5), up=(0, 0, 1))


def representatives(vm, primitive):
    p = vm.points
    if primitive == "vertex":
        return p
    if primitive == "cell":
        return p[np.asarray(vm.cells)].mean(axis=1)
    if primitive == "edge":
        return p[np.asarray(vm.edges)].mean(axis=1)
    raise AssertionError(primitive)


def inside(poly, q):
    """Even-odd point in polygon (numpy)."""
    poly = np.asarray(poly, float)
    a, b = poly, np.roll(poly, -1, axis=0)
    x, y = q[:, :1], q[:, 1:]
    cross = (a[:, 1] > y) != (b[:, 1] > y)
    xi = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / np.where(b[:, 1] != a[:, 1], b[:, 1] - a[:, 1], 1)
    return (np.sum(cross & (x < xi), axis=1) % 2) == 1


@pytest.mark.parametrize("primitive", ["vertex", "edge", "cell"])
def test_volume_lasso_selects_what_a_brute_force_projection_finds(oblique, primitive):
    scene, vm, view = oblique
    poly = [(20, 10), (120, 25), (140, 100), (60, 110), (30, 70)]
    got = scene.select(vm, "volume_lasso", primitive, view=view, polygon=poly)
    want = np.flatnonzero(inside(poly, project(view, representatives(vm, primitive))))
    assert len(want) > 0 and np.array_equal(np.asarray(got), want)
    mask = getattr(vm.selection, {"vertex": "vertices", "edge": "edges", "cell": "cells"}[primitive])
    assert np.array_equal(np.flatnonzero(mask), want)


def test_surface_lasso_selects_the_vertices_and_cells_facing_the_eye(oblique):
    scene, vm, view = oblique
    everything = [(0, 0), (W, 0), (W, H), (0, H)]
    got = scene.select(vm, "surface_lasso", "vertex", view=view, polygon=everything)
    p = vm.points
    # the eye looks from +x +y +z: the faces x = 1, y = 1, z = 1 are seen, nothing else
    want = np.flatnonzero(np.any(np.isclose(p, 1.0), axis=1))
    assert np.array_equal(np.asarray(got), want)
    cells = scene.select(vm, "surface_lasso", "cell", view=view, polygon=everything)
    ijk = np.stack(np.unravel_index(np.arange(27), (3, 3, 3)), axis=1)  # cell = i + 3 (j + 3 k): k, j, i
    assert np.array_equal(np.asarray(cells), np.flatnonzero(np.any(ijk == 2, axis=1)))


def test_toggle_picks_the_face_and_cell_under_the_click_and_a_second_toggle_clears_them(grid):
    scene, vm, view = grid
    top = np.array([[0.75, 0.25, 1.0]])  # over cell 5 (i = 1, j = 0, k = 1)
    click = tuple(project(view, top)[0])
    scene.select(vm, "toggle", "cell", view=view, point=click, mode="toggle")
    assert np.flatnonzero(vm.selection.cells).tolist() == [5]
    scene.select(vm, "toggle", "face", view=view, point=click, mode="toggle")
    (f,) = np.flatnonzero(vm.selection.faces)
    np.testing.assert_allclose(vm.points[vm.faces[f]].mean(axis=0), [0.75, 0.25, 1.0])
    scene.select(vm, "toggle", "cell", view=view, point=click, mode="toggle")
    assert not vm.selection.cells.any()
    vertex_click = tuple(project(view, np.array([[0.97, 0.03, 1.0]]))[0])
    scene.select(vm, "toggle", "vertex", view=view, point=vertex_click)
    assert np.flatnonzero(vm.selection.vertices).tolist() == [int(np.flatnonzero(np.all(vm.points == [1, 0, 1], 1))[0])]


def test_sphere_selects_within_the_radius_of_the_hit_point(grid):
    scene, vm, view = grid
    hit = np.array([0.6, 0.4, 1.0])
    got = scene.select(vm, "sphere", "vertex", view=view, point=tuple(project(view, hit[None])[0]), radius=0.6)
    want = np.flatnonzero(np.linalg.norm(vm.points - hit, axis=1) <= 0.6)
    assert len(want) > 3 and np.array_equal(np.asarray(got), want)


def test_component_selects_the_cells_connected_to_the_hit_one(scene):
    a, ca = hex_grid(2)
    b, cb = hex_grid(1, offset=(2.0, 0.0, 0.0))
    vm = scene.add(of.HexahedralMesh.from_arrays(np.concatenate([a, b]), np.concatenate([ca, cb + len(a)])))
    view = ortho_view(scene, (1.5, 0.5, 5), center=(1.5, 0.5, 0.5))
    got = scene.select(vm, "component", "cell", view=view, point=tuple(project(view, np.array([[2.5, 0.5, 1.0]]))[0]))
    assert np.asarray(got).tolist() == [8]
    got = scene.select(vm, "component", "vertex", view=view, point=tuple(project(view, np.array([[0.2, 0.5, 1.0]]))[0]))
    assert np.asarray(got).tolist() == list(range(27))


def test_selections_are_recorded_and_replay(oblique):
    scene, vm, view = oblique
    scene.select(vm, "volume_lasso", "cell", view=view, polygon=[(20, 10), (120, 25), (140, 100), (30, 70)])
    scene.select(vm, "surface_lasso", "vertex", view=view, polygon=[(0, 0), (W, 0), (W, H), (0, H)])
    assert any("'cell'" in line for line in scene.script_log())
    again = of.Scene()
    again.replay(scene.commands())
    (copy,) = [o for o in again.objects if o.type_name == "HexahedralMesh"]
    assert np.array_equal(copy.selection.cells, vm.selection.cells)
    assert np.array_equal(copy.selection.vertices, vm.selection.vertices)

"""Volume meshes from Python: the API of issue 21 on real files and on
hand-built cubes whose numbers are known, the volume plug-in's operations
(logged, undoable, replayable), properties, selections and misuse."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

# Cube corner v = x + 2 y + 4 z.
CUBE = np.array([[v & 1, (v >> 1) & 1, (v >> 2) & 1] for v in range(8)], dtype=float)
FIVE = [[0, 1, 2, 4], [3, 1, 2, 7], [5, 1, 4, 7], [6, 2, 4, 7], [1, 2, 4, 7]]
SIX = [[0, 1, 3, 7], [0, 1, 5, 7], [0, 2, 3, 7], [0, 2, 6, 7], [0, 4, 5, 7], [0, 4, 6, 7]]


def positive(points, tets):
    """Tets turned so that det(b - a, c - a, d - a) > 0 (numpy, independent of the library)."""
    t = np.array(tets)
    p = points[t]
    d = np.linalg.det(np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]], axis=1))
    t[d < 0] = t[d < 0][:, [0, 1, 3, 2]]
    return t


def hex_grid(n: int):
    g = np.arange(n + 1) / n
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    idx = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)  # noqa: E731
    cells = [[idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
              idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]
             for k in range(n) for j in range(n) for i in range(n)]
    return points, np.array(cells)


@pytest.mark.parametrize("tets, faces, edges", [(FIVE, 16, 18), (SIX, 18, 19)])
def test_cubes_of_tets(scene, tets, faces, edges):
    vm = scene.add(of.TetrahedralMesh.from_arrays(CUBE, positive(CUBE, tets)))
    assert not vm.is_built
    info = vm.info()
    assert (info["vertices"], info["edges"], info["faces"], info["cells"]) == (8, edges, faces, len(tets))
    assert info["vertices"] - info["edges"] + info["faces"] - info["cells"] == 1  # a ball
    assert info["volume"] == pytest.approx(1.0, abs=1e-14)
    assert info["boundary_faces"] == 12 and info["boundary_area"] == pytest.approx(6.0, abs=1e-14)
    assert info["boundary_closed"] and info["manifold"] and info["components"] == 1
    assert info["inverted_cells"] == 0
    surf = scene.plugins.volume.boundary(vm)
    assert isinstance(surf, of.TriangleMesh)
    s = surf.info()
    assert s["faces"] == 12 and s["boundary_loops"] == 0 and s["non_manifold_edges"] == 0 and s["genus"] == 0
    assert s["area"] == pytest.approx(6.0, abs=1e-14) and s["volume"] == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_array_equal(surf.points, vm.points[surf.vertex_map])


def test_hex_grid(scene):
    points, cells = hex_grid(2)
    vm = scene.add(of.HexahedralMesh.from_arrays(points, cells))
    info = vm.info()
    assert (info["vertices"], info["edges"], info["faces"], info["cells"]) == (27, 54, 36, 8)
    assert info["boundary_faces"] == 24 and info["boundary_area"] == pytest.approx(6.0)
    assert info["quality"] == "scaled_jacobian" and info["min_quality"] == pytest.approx(1.0)
    np.testing.assert_allclose(vm.cell_volumes(), 0.125, atol=1e-15)
    surf = scene.plugins.volume.boundary(vm)
    assert isinstance(surf, of.PolyMesh) and surf.n_faces == 24
    tri = scene.plugins.volume.boundary(vm, triangulate=True)
    assert isinstance(tri, of.TriangleMesh) and tri.n_faces == 48
    assert tri.info()["volume"] == pytest.approx(1.0)


def test_issue_example_on_the_bunny(scene, data_dir):
    vm = scene.load(data_dir / "volume" / "bunny_tet.mesh")
    assert isinstance(vm, of.TetrahedralMesh) and isinstance(vm, of.VolumeMesh)
    assert vm.n_cells == 34055 and vm.n_vertices == 5433
    cells = vm.cells
    assert cells.shape == (34055, 4) and cells.dtype == np.int32 and not cells.flags.writeable
    info = vm.info()
    assert info["cells"] == 34055 and info["inverted_cells"] == 0 and info["manifold"]
    assert 0 < info["min_quality"] < info["mean_quality"] <= 1
    # Tet volumes from numpy against the library's.
    p = vm.points[cells]
    ref = np.linalg.det(np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]], axis=1)) / 6
    np.testing.assert_allclose(vm.cell_volumes(), ref, rtol=1e-9, atol=1e-18)
    surf = scene.plugins.volume.boundary(vm)
    assert isinstance(surf, of.TriangleMesh)
    assert surf.n_faces == info["boundary_faces"] == 670
    np.testing.assert_array_equal(surf.points, vm.points[surf.vertex_map])
    assert surf.info()["volume"] == pytest.approx(info["volume"], rel=1e-12)
    # The surface's faces are the volume's boundary faces, vertex for vertex.
    faces = surf.vertex_map[surf.faces]
    np.testing.assert_array_equal(np.sort(faces, axis=1), np.sort(vm.boundary_faces(), axis=1))


def test_cut_color_undo_and_replay(scene, data_dir):
    vm = scene.load(data_dir / "volume" / "cinolib_sphere_tet.mesh")
    center = vm.points.mean(axis=0)
    counts = scene.plugins.volume.cut(vm, plane=(tuple(center), (1, 0, 0)))
    sides = vm.cut_sides()
    assert counts == {"kept": int((sides == 0).sum()), "cut": int((sides == 1).sum()), "removed": int((sides == 2).sum())}
    # Removed cells are exactly those with a vertex in front and none behind (numpy).
    s = (vm.points[vm.cells] - center) @ np.array([1.0, 0, 0])
    np.testing.assert_array_equal(sides == 2, (s > 0).any(axis=1) & ~(s < 0).any(axis=1))
    assert vm.cut_plane == (tuple(center), (1.0, 0.0, 0.0))
    scene.plugins.volume.color_by_quality(vm)
    assert vm.colored_by == "quality:radius_ratio" and vm.cell_colors.shape == (vm.n_cells, 4)
    scene.undo(vm)
    assert vm.cell_colors is None and vm.cut_plane is not None
    scene.undo(vm)
    assert vm.cut_plane is None
    scene.redo(vm)
    assert vm.cut_plane == (tuple(center), (1.0, 0.0, 0.0))
    surf = scene.plugins.volume.boundary(vm)
    log = scene.script_log()
    replayed = of.Scene()
    replayed.replay(log)
    again = replayed.object(vm.id)
    assert again.cut_plane == vm.cut_plane
    np.testing.assert_array_equal(replayed.object(surf.id).faces, surf.faces)


def test_color_by_property_and_quality_stats(scene, data_dir):
    vm = scene.load(data_dir / "volume" / "box.msh")
    assert "gmsh:physical" in vm.properties.cells
    scene.plugins.volume.color_by_property(vm, property="gmsh:physical")
    assert vm.colored_by == "property:gmsh:physical"
    with pytest.raises(ValueError, match="no cell property 'nope'.*gmsh:physical"):
        scene.plugins.volume.color_by_property(vm, property="nope")
    q = vm.quality("radius_ratio")
    stats = scene.plugins.volume.quality(vm, threshold=0.5)
    assert stats["min"] == pytest.approx(q.min()) and stats["max"] == pytest.approx(q.max())
    assert stats["below_threshold"] == int((q < 0.5).sum())
    d = vm.quality("min_dihedral")
    assert 0 < d.min() < 70.53 and np.all(d <= 70.5288 + 1e-9)  # the regular tet's is the largest


def test_properties_views_and_selection(scene):
    points, cells = hex_grid(2)
    vm = scene.add(of.HexahedralMesh.from_arrays(points, cells))
    vm.properties.cells["ref"] = np.arange(8, dtype=np.int32)
    view = vm.properties.cells["ref"]
    view[3] = 42
    assert vm.properties.cells["ref"][3] == 42 and list(vm.properties.cells) == ["ref"]
    vm.properties.vertices["u"] = np.ones((27, 3))
    assert vm.properties.vertices["u"].shape == (27, 3)
    with pytest.raises(ValueError, match="needs 8 rows"):
        vm.properties.cells["bad"] = np.zeros(7)
    with pytest.raises(KeyError, match="no cells property 'x'.*ref"):
        vm.properties.cells["x"]
    del vm.properties.cells["ref"]
    assert "ref" not in vm.properties.cells
    assert view[3] == 42  # a view keeps its array alive
    vm.selection.cells[[1, 2]] = True
    assert vm.selection.cells.sum() == 2
    vm.selection.faces = np.ones(vm.n_faces, dtype=bool)
    assert vm.selection.faces.all()


def test_views_follow_the_storage_and_outlive_the_object(scene, data_dir):
    vm = scene.load(data_dir / "volume" / "hexahexa_2x2x2.mesh")
    pts, faces, cells = vm.points, vm.face_vertices, vm.cells
    pts[0, 0] = -1.0
    vm.update(of.Update.GEOMETRY)
    assert vm.points[0, 0] == -1.0
    scene.remove(vm)
    assert pts[0, 0] == -1.0 and faces.size and cells.shape == (8, 8)
    with pytest.raises(of.ObjectDeletedError):
        vm.n_cells


def test_polyhedra_from_faces_and_misuse():
    # A unit cube as one polyhedron: its six faces listed outward, seen reversed (2 f + 1) by the cell.
    faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    vm = of.VolumeMesh.from_faces(CUBE, faces, [[2 * f + 1 for f in range(6)]])
    assert vm.cell_volumes()[0] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="not closed"):
        of.VolumeMesh.from_faces(CUBE, faces, [[1, 3, 5, 7, 9]])
    with pytest.raises(ValueError, match="at least 3"):
        of.VolumeMesh.from_faces(CUBE, [[0, 1]] + faces, [[1, 3, 5, 7]])
    with pytest.raises(IndexError, match="out of range"):
        of.TetrahedralMesh.from_arrays(CUBE, [[0, 1, 2, 8]])
    with pytest.raises(ValueError, match=r"\(c, 4\)"):
        of.TetrahedralMesh.from_arrays(CUBE, np.zeros((1, 8), dtype=int))
    with pytest.raises(ValueError, match="faces have different sizes"):
        of.VolumeMesh.from_cells(CUBE, [10, 14], [0, 4, 9], [0, 1, 2, 4, 0, 1, 3, 2, 4]).faces


def test_mixed_cells_and_cut_refusals(scene):
    # A pyramid on a tet-free base plus a tet: a VolumeMesh of mixed cells.
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 1], [0.5, 0.5, -1]], float)
    vm = scene.add(of.VolumeMesh.from_cells(pts, [14, 14], [0, 5, 10], [0, 1, 2, 3, 4, 0, 3, 2, 1, 5]))
    assert type(vm) is of.VolumeMesh
    np.testing.assert_allclose(vm.cell_volumes(), [1 / 3, 1 / 3])
    info = vm.info()
    assert info["boundary_faces"] == 8 and info["manifold"] and info["faces"] == 9
    with pytest.raises(ValueError, match="plane must be"):
        scene.plugins.volume.cut(vm, plane=(0, 0, 0))
    with pytest.raises(ValueError, match="non-zero"):
        scene.plugins.volume.cut(vm, plane=((0, 0, 0), (0, 0, 0)))
    assert vm.cut_plane is None  # a refused cut changes nothing

"""Volume mesh files: every shared file loads; counts, volumes and boundary
areas agree with meshio reading the same files (volumes and boundaries
recomputed here in numpy by face hashing); every format round-trips to
identical arrays and meshio reads what we write; bad input gives a
FileFormatError naming the file and where, or a warning where the data
can be kept."""
from __future__ import annotations

import logging
import os
import struct

import meshio
import numpy as np
import pytest

import openflipper as of

VOLUME_FILES = sorted(os.listdir(os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data", "volume")))
# meshio 5.3 cannot read hand.msh (MSH 2.2 binary: it mismatches cell data and blocks); it reads hand.mesh, the same mesh.
MESHIO_FILES = [f for f in VOLUME_FILES if f.rsplit(".", 1)[1] in ("mesh", "msh", "vtk", "inp") and f != "hand.msh"]

# Our faces of each cell type (outward, for numpy's own boundary extraction).
HEX_FACES = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
TET_FACES = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]]


def numpy_boundary(cells: np.ndarray, local_faces) -> np.ndarray:
    """Boundary faces by hashing sorted vertex tuples: the faces that occur once."""
    faces = np.concatenate([cells[:, f] for f in local_faces])
    key = np.sort(faces, axis=1)
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    return faces[counts[inverse.ravel()] == 1]


def fan_area(points, faces) -> float:
    p = points[faces]
    return sum(0.5 * np.linalg.norm(np.cross(p[:, i] - p[:, 0], p[:, i + 1] - p[:, 0]), axis=1).sum()
               for i in range(1, faces.shape[1] - 1))


def hex_volumes(points, hexes) -> np.ndarray:
    """Trilinear hex volumes: the divergence theorem over bilinear faces is the mean of both diagonal splits."""
    p = points[hexes]
    tri = lambda a, b, c: np.einsum("ij,ij->i", a, np.cross(b, c)) / 6  # noqa: E731
    v = np.zeros(len(hexes))
    for f in HEX_FACES:
        a, b, c, d = (p[:, k] for k in f)
        v += (tri(a, b, c) + tri(a, c, d) + tri(b, c, d) + tri(b, d, a)) / 2
    return v


def tet_volumes(points, tets) -> np.ndarray:
    p = points[tets]
    return np.linalg.det(np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]], axis=1)) / 6


@pytest.mark.parametrize("name", VOLUME_FILES)
def test_every_shared_volume_file_loads(scene, data_dir, name):
    vm = scene.load(data_dir / "volume" / name)
    assert isinstance(vm, of.VolumeMesh) and vm.n_cells > 0
    info = vm.info()
    assert info["cells"] == vm.n_cells and np.isfinite(info["volume"]) and info["boundary_faces"] > 0
    assert info["boundary_closed"]  # every shared volume file bounds a closed region
    assert len(vm.boundary_halffaces) == info["boundary_faces"]
    assert np.all(vm.face_cells[vm.boundary_halffaces // 2].min(axis=1) == -1)


@pytest.mark.parametrize("name", MESHIO_FILES)
def test_counts_volumes_and_boundary_against_meshio(scene, data_dir, name):
    path = data_dir / "volume" / name
    ref = meshio.read(path)
    vm = scene.load(path)
    ref_points = ref.points if ref.points.shape[1] == 3 else np.c_[ref.points, np.zeros(len(ref.points))]
    # meshio reads Medit version 1 files in single precision; we keep the digits as written.
    np.testing.assert_array_equal(vm.points.astype(ref_points.dtype), ref_points)
    points = vm.points
    kind = "tetra" if isinstance(vm, of.TetrahedralMesh) else "hexahedron"
    # Second-order tets read as their corners.
    ref_cells = np.concatenate([c.data[:, :4] if c.type == "tetra10" else c.data for c in ref.cells if c.type in (kind, kind + "10")])
    np.testing.assert_array_equal(vm.cells, ref_cells)
    volumes = tet_volumes(points, ref_cells) if kind == "tetra" else hex_volumes(points, ref_cells)
    np.testing.assert_allclose(vm.cell_volumes(), volumes, rtol=1e-9, atol=1e-15 * np.abs(volumes).max())
    info = vm.info()
    assert info["volume"] == pytest.approx(volumes.sum(), rel=1e-12)
    boundary = numpy_boundary(ref_cells, TET_FACES if kind == "tetra" else HEX_FACES)
    assert info["boundary_faces"] == len(boundary)
    ours = vm.boundary_faces()
    np.testing.assert_array_equal(np.unique(np.sort(ours, axis=1), axis=0), np.unique(np.sort(boundary, axis=1), axis=0))
    # Non-planar quads: each side splits its faces along one diagonal, not always the same.
    assert info["boundary_area"] == pytest.approx(fan_area(points, boundary), rel=1e-12 if kind == "tetra" else 1e-3)
    assert info["boundary_area"] == pytest.approx(fan_area(vm.points, ours), rel=1e-12)


def test_binary_msh_22_against_the_same_mesh_in_medit(scene, data_dir):
    binary = scene.load(data_dir / "volume" / "hand.msh")
    medit = scene.load(data_dir / "volume" / "hand.mesh")
    ref = meshio.read(data_dir / "volume" / "hand.mesh")
    np.testing.assert_array_equal(binary.points, medit.points)
    np.testing.assert_array_equal(binary.cells, medit.cells)
    np.testing.assert_array_equal(binary.cells, ref.cells_dict["tetra"])
    np.testing.assert_array_equal(binary.surface_elements[1].reshape(-1, 3), ref.cells_dict["triangle"])


def arrays_of(vm) -> dict:
    out = {"type": type(vm).__name__, "points": vm.points.copy()}
    if isinstance(vm, (of.TetrahedralMesh, of.HexahedralMesh)):
        out["cells"] = vm.cells.copy()
    else:
        out.update(face_vertices=vm.face_vertices.copy(), face_offsets=vm.face_offsets.copy(),
                   cell_halffaces=vm.cell_halffaces.copy(), cell_offsets=vm.cell_offsets.copy())
    return out


def assert_same(a: dict, b: dict):
    assert a.keys() == b.keys() and a["type"] == b["type"]
    for k in a:
        if k != "type":
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def props(vm, entity):
    return {k: np.array(v) for k, v in getattr(vm.properties, entity).items()}


def assert_props(a: dict, b: dict, names=None):
    for k in names if names is not None else a:
        assert k in b, k
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


ELEMENT_FORMATS = ["mesh", "msh-ascii", "msh", "vtk-ascii", "vtk", "inp"]
FACE_FORMATS = ["ovm", "ovmb", "hedra"]


def save(scene, vm, tmp_path, fmt):
    ext = fmt.split("-")[0]
    path = tmp_path / f"out.{ext}"
    scene.save(vm, path, binary=not fmt.endswith("-ascii"))
    return path


@pytest.mark.parametrize("fmt", ELEMENT_FORMATS + FACE_FORMATS)
@pytest.mark.parametrize("name", VOLUME_FILES)
def test_round_trips_to_identical_arrays(scene, data_dir, tmp_path, name, fmt):
    vm = scene.load(data_dir / "volume" / name)
    polyhedral = type(vm) is of.VolumeMesh
    if polyhedral and fmt.split("-")[0] in ("mesh", "msh", "vtk", "inp"):
        with pytest.raises(ValueError, match="polyhedra"):
            save(scene, vm, tmp_path, fmt)
        return
    back = scene.load(save(scene, vm, tmp_path, fmt))
    assert_same(arrays_of(vm), arrays_of(back))
    ext = fmt.split("-")[0]
    if ext == os.path.splitext(name)[1][1:] or (ext, name.rsplit(".", 1)[1]) in (("ovm", "ovmb"), ("ovmb", "ovm")):
        # The same format (or OpenVolumeMesh's other one): every property comes back.
        for entity in ("vertices", "edges", "halfedges", "faces", "halffaces", "cells", "mesh", "surface_elements"):
            assert_props(props(vm, entity), props(back, entity))
        assert back.group_names == vm.group_names
        np.testing.assert_array_equal(back.surface_elements[1], vm.surface_elements[1])
    if ext in ("ovm", "ovmb", "hedra") and not isinstance(vm, (of.TetrahedralMesh, of.HexahedralMesh)):
        np.testing.assert_array_equal(back.face_vertices, vm.face_vertices)
    if ext in ("ovm", "ovmb"):
        np.testing.assert_array_equal(back.edges, vm.edges)
        np.testing.assert_array_equal(back.face_halfedges, vm.face_halfedges)
        np.testing.assert_array_equal(back.cell_halffaces, vm.cell_halffaces)


@pytest.mark.parametrize("fmt", ["mesh", "msh-ascii", "msh", "vtk-ascii", "vtk"])
@pytest.mark.parametrize("name", ["cuubat.msh", "sibl_sphere_hex.mesh", "octopus-low.mesh"])
def test_meshio_reads_what_we_write(scene, data_dir, tmp_path, name, fmt):
    vm = scene.load(data_dir / "volume" / name)
    ref = meshio.read(save(scene, vm, tmp_path, fmt))
    np.testing.assert_array_equal(ref.points, vm.points)
    kind = "tetra" if isinstance(vm, of.TetrahedralMesh) else "hexahedron"
    np.testing.assert_array_equal(np.concatenate([c.data for c in ref.cells if c.type == kind]), vm.cells)


def test_properties_of_every_kind_round_trip(scene, tmp_path):
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], float)
    vm = scene.add(of.TetrahedralMesh.from_arrays(points, [[0, 1, 2, 3], [1, 3, 2, 4]]))
    vm.properties.vertices["weight"] = np.linspace(0, 1, 5)
    vm.properties.vertices["flow"] = np.arange(15, dtype=np.float32).reshape(5, 3)
    vm.properties.cells["region"] = np.array([3, -4], dtype=np.int32)
    vm.properties.faces["tag"] = np.arange(vm.n_faces, dtype=np.int64)
    vm.properties.halffaces["constraint"] = np.linspace(-1, 1, 2 * vm.n_faces)
    vm.properties.edges["sharp"] = (np.arange(vm.n_edges) % 2).astype(bool)
    for ext in ("ovm", "ovmb"):
        back = scene.load(save(scene, vm, tmp_path, ext))
        for entity in ("vertices", "edges", "faces", "halffaces", "cells"):
            a, b = props(vm, entity), props(back, entity)
            assert a.keys() == b.keys()
            for k in a:
                assert a[k].dtype == b[k].dtype, (ext, k)
            assert_props(a, b)
    for fmt in ("msh-ascii", "msh", "vtk-ascii", "vtk"):
        back = scene.load(save(scene, vm, tmp_path, fmt))
        assert_props(props(vm, "vertices"), props(back, "vertices"))
        np.testing.assert_array_equal(back.properties.cells["region"], [3, -4])


def test_ovm_properties_from_the_shared_cube(scene, data_dir):
    vm = scene.load(data_dir / "volume" / "Cube_with_props.ovm")
    np.testing.assert_array_equal(vm.properties.vertices["Vertex Weights"],
                                  np.array([1.363, 6.334, 2.766, 8.348, 4.214, 2.136, 7.114, 0.651], dtype=np.float32))
    np.testing.assert_array_equal(vm.properties.edges["Edge Tag"], [1, 1, 0, 1, 1, 0, 0, 1, 0, 0, 1, 1])
    np.testing.assert_array_equal(vm.properties.faces["Face Selection"], [1, 1, 0, 1, 1, 0])
    assert vm.properties.halffaces["HalfFace Constraints"][0] == 1.22354
    # The file lists its cell's half-faces pointing out of it: inverted by OpenVolumeMesh's orientation.
    assert vm.info()["inverted_cells"] == 1 and vm.cell_volumes()[0] == pytest.approx(-8)


def test_surface_elements_and_physical_groups(scene, data_dir, tmp_path):
    vm = scene.load(data_dir / "volume" / "box.msh")
    ref = meshio.read(data_dir / "volume" / "box.msh")
    offsets, vertices = vm.surface_elements
    tris = np.concatenate([c.data for c in ref.cells if c.type == "triangle"])
    np.testing.assert_array_equal(vertices.reshape(-1, 3), tris)
    np.testing.assert_array_equal(vm.properties.cells["gmsh:physical"], ref.cell_data_dict["gmsh:physical"]["tetra"])
    np.testing.assert_array_equal(vm.properties.surface_elements["gmsh:physical"], ref.cell_data_dict["gmsh:physical"]["triangle"])
    assert sorted(g[2] for g in vm.group_names) == sorted(ref.field_data)
    for fmt in ("msh-ascii", "msh"):
        back = scene.load(save(scene, vm, tmp_path, fmt))
        assert back.group_names == vm.group_names
        for entity in ("cells", "surface_elements"):
            for k in ("gmsh:physical", "gmsh:geometrical"):
                np.testing.assert_array_equal(getattr(back.properties, entity)[k], getattr(vm.properties, entity)[k])
    medit = scene.load(data_dir / "volume" / "octopus-low.mesh")
    assert medit.surface_elements[0].size - 1 == 898 and "medit:ref" in medit.properties.surface_elements


def test_higher_order_cells_are_read_as_corners_with_a_warning(scene, data_dir, caplog):
    with caplog.at_level(logging.WARNING):
        vm = scene.load(data_dir / "volume" / "quadratic_sphere_tet.msh")
    assert "722 order-2 tetrahedron10 elements (10 nodes) read as their 4 corners" in caplog.text
    assert vm.n_cells == 722 and vm.info()["unreferenced_vertices"] > 0


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_bytes(text.encode() if isinstance(text, str) else text)
    return p


MEDIT = "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 {v} 0\nEnd\n"


@pytest.mark.parametrize("name, text, where, what", [
    ("a.mesh", MEDIT.format(v=5), "line 11", "uses vertex 5, but the file has 4 vertices"),
    ("b.mesh", MEDIT.replace("Vertices\n4", "Vertices\n5").format(v=4), "line 9", "the count says 5 records"),
    ("c.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
              "$Elements\n1\n1 4 2 0 1 1 2 3 9\n$EndElements\n", "line 12", "element 1 uses node 9"),
    ("d.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n$EndNodes\n", "line 8", "the count says 4 nodes"),
    ("e.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
              "CELLS 1 5\n4 0 1 2 7\nCELL_TYPES 1\n10\n", "", "cell 0 uses point 7, but there are 3 points"),
    ("f.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0\n",
              "line 7", "POINTS: expected 12 values, found 9"),
    ("g.ovm", "OVM ASCII\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nEdges\n2\n0 1\n1 2\nFaces\n1\n2 0 2\nPolyhedra\n0\n", "",
              "face 0 has 2 half-edges (a face needs at least 3)"),
    ("h.ovm", "OVM ASCII\nVertices\n2\n0 0 0\n1 0 0\nEdges\n1\n0 5\nFaces\n0\nPolyhedra\n0\n", "line 8", "edge 0 uses vertex 5"),
    ("i.hedra", "4 4 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n3 1 2 4\n3 1 3 4\n2 2 3\n4 1 2 3 4\n", "",
              "face 4 has 2 vertices"),
    ("j.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n", "line 5", "uses node 3, which no *NODE defines"),
])
def test_bad_input_names_file_and_place(tmp_path, name, text, where, what):
    path = write(tmp_path, name, text)
    with pytest.raises(of.FileFormatError) as e:
        of.Scene().load(path)
    msg = str(e.value)
    assert str(path) in msg and what in msg and where in msg, msg


def test_a_hex_whose_faces_do_not_close(data_dir, tmp_path):
    # Cube_with_props.ovm with one face left out of its cell: the cell does not close.
    text = (data_dir / "volume" / "Cube_with_props.ovm").read_text()
    broken = text.replace("6 1 2 5 6 9 10", "5 1 2 5 6 9")
    assert broken != text
    with pytest.raises(of.FileFormatError, match="cell 0 is not closed: the edge .* belongs to 1 of its faces"):
        of.Scene().load(write(tmp_path, "open.ovm", broken))


def test_a_face_the_wrong_way_round_is_kept_and_counted(data_dir, tmp_path):
    # One face's half-edges listed the other way round: the cell still closes.
    text = (data_dir / "volume" / "Cube_with_props.ovm").read_text()
    turned = text.replace("4 8 10 12 14", "4 15 13 11 9")
    assert turned != text
    vm = of.Scene().load(write(tmp_path, "turned.ovm", turned))
    assert vm.info()["orientation_conflicts"] == 1


@pytest.mark.parametrize("source, fmt", [("Cylinder.ovmb", None), ("hand.msh", None), ("ellipsoid_hex.vtk", "vtk")])
def test_truncated_binary_files(scene, data_dir, tmp_path, source, fmt):
    if fmt:  # a binary copy made by our writer
        data = save(scene, scene.load(data_dir / "volume" / source), tmp_path, fmt).read_bytes()
    else:
        data = (data_dir / "volume" / source).read_bytes()
    for cut in (len(data) // 3, len(data) - 7):
        path = write(tmp_path, "cut" + os.path.splitext(source)[1], data[:cut])
        with pytest.raises(of.FileFormatError) as e:
            of.Scene().load(path)
        assert str(path) in str(e.value)


def test_counts_that_disagree_in_ovmb(data_dir, tmp_path):
    data = bytearray((data_dir / "volume" / "Cylinder.ovmb").read_bytes())
    struct.pack_into("<Q", data, 16, 400)  # the header's vertex count: 399 -> 400
    with pytest.raises(of.FileFormatError, match="the header says 400 vertices, the chunks hold 399"):
        of.Scene().load(write(tmp_path, "counts.ovmb", bytes(data)))


def test_malformed_abaqus_and_gmsh_files(data_dir, caplog):
    bad = data_dir / "malformed"
    with pytest.raises(of.FileFormatError, match="line 3: \\*NODE: expected numbers, found 'test_bad_nodes,'"):
        of.Scene().load(bad / "sibl_four_quads_bad_nodes.inp")
    with pytest.raises(of.FileFormatError, match="line 14: \\*ELEMENT: expected numbers"):
        of.Scene().load(bad / "sibl_four_quads_bad_elements.inp")
    with caplog.at_level(logging.WARNING):
        quads = of.Scene().load(bad / "sibl_four_quads_bad_boundary.inp")
    assert isinstance(quads, of.PolyMesh) and quads.n_faces == 4 and "skipped keywords *BOUNDARY" in caplog.text
    caplog.clear()
    with caplog.at_level(logging.WARNING):
        bowtie = of.Scene().load(bad / "sibl_one_quad_bowtie.inp")
    assert bowtie.n_faces == 1 and "cross themselves (bow-ties)" in caplog.text
    caplog.clear()
    with caplog.at_level(logging.WARNING):
        view = of.Scene().load(bad / "gmsh_view5.msh")
    assert view.n_faces == 2 and "ends with '$EndElememtData'" in caplog.text


def test_inverted_tets_are_reported_not_refused(tmp_path):
    path = write(tmp_path, "inv.mesh", MEDIT.format(v=4).replace("1 2 3 4 0", "2 1 3 4 0"))
    vm = of.Scene().load(path)
    assert vm.info()["inverted_cells"] == 1 and vm.cell_volumes()[0] == pytest.approx(-1 / 6)

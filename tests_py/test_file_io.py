"""File plug-ins through the Python API: every mesh and point cloud in
../shared/data loads with the counts an independent reader (trimesh) and
the data README give; malformed files raise FileFormatError; round trips."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

import openflipper as of

trimesh = pytest.importorskip("trimesh")

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"
MESH_EXTS = {".obj", ".off", ".ply", ".stl"}
MESHES = sorted(p for p in (DATA / "meshes").glob("*") if p.suffix in MESH_EXTS)
CLOUDS = sorted(p for p in (DATA / "pointclouds").glob("*") if p.suffix in {".ply", ".xyz"})

# Files trimesh reads differently; the README's counts (from a separate
# numpy script) are the reference there.
TRIMESH_CANNOT_READ = {
    "igea.ply": "tristrips element",
    "cow.ply": "tristrips element",
    "inspired_mesh_quads_Conjugate.off": "face records wrapped over several lines",
    "lion_vase_poly.off": "mixed polygon sizes",
}
TRIMESH_VERTEX_COUNT_DIFFERS: dict[str, str] = {}


def readme_counts() -> dict[str, tuple[int, int]]:
    text = (DATA / "README.md").read_text()
    return {m[1]: (int(m[2]), int(m[3])) for m in re.finditer(r"`meshes/([^`]+)` .*?\| V=(\d+) F=(\d+)", text)}


README = readme_counts()


def triangle_count(m) -> int:
    """Faces after fan triangulation (what trimesh reports for polygons)."""
    if isinstance(m, of.PolyMesh):
        return int((np.diff(np.asarray(m.face_offsets)) - 2).sum())
    return m.info()["faces"]


def trimesh_counts(path: Path) -> tuple[int, int]:
    """(vertices, triangles) as trimesh reads the file."""
    if path.suffix == ".obj":  # the OBJ loader itself: no textures (which would need PIL), order kept
        with open(path, "rb") as f:
            parts = list(trimesh.exchange.obj.load_obj(f, skip_materials=True, maintain_order=True)["geometry"].values())
        faces = [np.asarray(g["faces"]) for g in parts]
        return sum(len(g["vertices"]) for g in parts), sum(len(x) * (x.shape[1] - 2) for x in faces)
    t = trimesh.load(path, process=False, force="mesh")
    v = np.asarray(t.vertices)
    if path.suffix == ".stl":  # trimesh keeps STL corners separate: weld exactly, as we do
        return len(np.unique(v, axis=0)), len(t.faces)
    return len(v), len(t.faces)


@pytest.mark.parametrize("path", MESHES, ids=lambda p: p.name)
def test_mesh_counts(path: Path) -> None:
    scene = of.Scene()
    m = scene.load(str(path))
    info = m.info()
    assert path.name in README, "no README entry"
    # info() counts the mesh as built: the file's vertices and the copies a non-manifold file needs
    assert info["vertices"] == m.n_vertices
    file_vertices = info["vertices"] - info["load_repairs"]["split_vertices"]
    assert (file_vertices, info["faces"]) == README[path.name]
    if path.name in TRIMESH_CANNOT_READ:
        return
    tv, tf = trimesh_counts(path)
    assert triangle_count(m) == tf
    if path.name not in TRIMESH_VERTEX_COUNT_DIFFERS:
        assert file_vertices == tv


@pytest.mark.parametrize("path", CLOUDS, ids=lambda p: p.name)
def test_point_cloud_counts(path: Path) -> None:
    pc = of.Scene().load(str(path))
    assert isinstance(pc, of.PointCloud)
    assert pc.info()["vertices"] == len(trimesh.load(path, process=False).vertices)


def test_polygon_and_triangle_types() -> None:
    scene = of.Scene()
    assert isinstance(scene.load(str(DATA / "meshes" / "spot_quadrangulated.obj")), of.PolyMesh)
    assert isinstance(scene.load(str(DATA / "meshes" / "spot_triangulated.obj")), of.TriangleMesh)
    tri = scene.load(str(DATA / "meshes" / "torus_quad.off"))
    assert isinstance(tri, of.PolyMesh)
    faces = tri.faces_padded()
    assert faces.shape == (25, 4)


MALFORMED_ERRORS = {
    "assimp_OutOfMemory.off": "353535235358 vertices",
    "assimp_box_UTF16BE.obj": "UTF-16",
    "assimp_empty.obj": "empty file",
    "assimp_empty.off": "empty file",
    "assimp_empty.ply": "empty file",
    "assimp_invalid.off": "line 2",
    "assimp_malformed.obj": "line 23",
    "assimp_number_formats.obj": "line 11",
    "assimp_pond.0.ply": "byte 276",
    "trimesh_empty.stl": "no triangles",
    "trimesh_ply_empty_header.ply": "no vertex element",
    "trimesh_stl_empty_bin.stl": "no triangles",
}
MALFORMED = sorted(p for p in (DATA / "malformed").glob("*") if p.suffix in MESH_EXTS)


@pytest.mark.parametrize("path", MALFORMED, ids=lambda p: p.name)
def test_malformed(path: Path) -> None:
    scene = of.Scene()
    before = len(scene.objects)
    expected = MALFORMED_ERRORS.get(path.name)
    if expected is None:  # a legitimate edge case: loads
        obj = scene.load(str(path))
        assert obj.info()["vertices"] > 0
        return
    with pytest.raises(of.FileFormatError) as err:
        scene.load(str(path))
    assert isinstance(err.value, ValueError)
    assert str(path) in str(err.value) and expected in str(err.value)
    assert len(scene.objects) == before  # nothing half-loaded


@pytest.mark.parametrize("ext", ["obj", "off", "ply", "stl", "om"])
def test_mesh_round_trip(tmp_path: Path, ext: str) -> None:
    scene = of.Scene()
    m = scene.load(str(DATA / "meshes" / "bunny.off"))
    out = tmp_path / f"bunny.{ext}"
    scene.save(m, str(out))
    back = scene.load(str(out))
    assert back.info()["vertices"] == m.info()["vertices"]
    assert back.info()["faces"] == m.info()["faces"]
    if ext == "stl":
        np.testing.assert_allclose(np.sort(back.points, axis=0), np.sort(m.points, axis=0), atol=1e-6)
    else:
        np.testing.assert_array_equal(back.points, m.points)


@pytest.mark.parametrize("ext", ["ply", "xyz", "pts"])
def test_point_cloud_round_trip(tmp_path: Path, ext: str) -> None:
    scene = of.Scene()
    pc = scene.load(str(DATA / "pointclouds" / "kitten.xyz"))
    out = tmp_path / f"kitten.{ext}"
    scene.save(pc, str(out))
    back = scene.load(str(out))
    np.testing.assert_array_equal(back.points, pc.points)


def test_truncated_binary_ply_raises(tmp_path: Path) -> None:
    data = (DATA / "meshes" / "horse.ply").read_bytes()
    scene = of.Scene()
    for cut in range(300, len(data), len(data) // 16):
        p = tmp_path / "cut.ply"
        p.write_bytes(data[:cut])
        with pytest.raises(of.FileFormatError, match="byte"):
            scene.load(str(p))


def _obj_corner_texcoords(path: Path):
    """An independent read of an OBJ's faces and per-corner vt coordinates (plain v/vt[/vn] corners)."""
    vt, faces, corners = [], [], []
    for line in path.read_text().splitlines():
        t = line.split()
        if t and t[0] == "vt":
            vt.append([float(t[1]), float(t[2])])
        elif t and t[0] == "f":
            faces.append([int(c.split("/")[0]) - 1 for c in t[1:]])
            corners.append([int(c.split("/")[1]) - 1 for c in t[1:]])
    return np.array(faces), np.array(vt, np.float32)[np.array(corners)]


@pytest.mark.parametrize("name", ["spot_triangulated.obj", "spot_quadrangulated.obj"])
def test_obj_texture_seams_keep_per_corner_texcoords(tmp_path: Path, name: str) -> None:
    """Spot has more vt than v (seams): the texcoords stay per corner (halfedge texcoords), the surface is not
    cut along the seams, and an OBJ round trip keeps both."""
    faces, uv = _obj_corner_texcoords(DATA / "meshes" / name)
    s = of.Scene()
    m = s.load(DATA / "meshes" / name)
    assert m.texcoords is None and m.n_vertices == int(faces.max()) + 1
    padded = m.faces_padded() if hasattr(m, "faces_padded") else np.asarray(m.faces)
    assert np.array_equal(padded, faces)
    assert np.array_equal(m.corner_texcoords, uv.reshape(-1, 2))
    info = m.info()
    assert info["boundary_loops"] == 0 and info["components"] == 1  # closed: the seams are not boundaries
    s.save(m, tmp_path / "out.obj")
    again = s.load(tmp_path / "out.obj")
    assert np.array_equal(again.corner_texcoords, m.corner_texcoords)
    assert len(np.unique(uv.reshape(-1, 2), axis=0)) == (tmp_path / "out.obj").read_text().count("\nvt ")
    with pytest.raises(ValueError, match="one row per face corner"):
        m.set_corner_texcoords(np.zeros((3, 2), np.float32))
    flipped = m.corner_texcoords[:, ::-1].copy()
    m.set_corner_texcoords(flipped)
    assert np.array_equal(m.corner_texcoords, flipped)


def test_refused_write_says_which_types_each_extension_takes(tmp_path: Path) -> None:
    scene = of.Scene()
    m = scene.load(str(DATA / "meshes" / "bunny.off"))
    with pytest.raises(ValueError) as err:
        scene.save(m, tmp_path / "bunny.xyz")
    message = str(err.value)
    assert "cannot write a TriangleMesh as '.xyz'" in message
    assert "xyz (PointCloud)" in message and "pts (PointCloud)" in message
    assert "ply (TriangleMesh, PolyMesh, PointCloud)" in message and "off (TriangleMesh, PolyMesh)" in message
    assert not (tmp_path / "bunny.xyz").exists()

"""What a load repairs is reported, and info() describes the mesh as it is.

Files are written from their description (mesh_files.py): vertices shared
by closed fans (a bow-tie of two tetrahedra), an edge with three faces,
a duplicated face, degenerate faces, polygons that repeat a vertex, a
Blender 2.4x PLY header. info() must agree with n_vertices and the points
before the build, after it and after an update; the repairs are counted in
info()['load_repairs'] and said in a warning."""
from __future__ import annotations

import logging
import math
from collections import defaultdict

import numpy as np
import pytest

import openflipper as of
from mesh_files import WRITERS, obj_text, off_text, ply_ascii, ply_binary, stl_ascii, stl_binary, tetrahedron, write
from test_mesh_info import reference_info

FORMATS = sorted(WRITERS)


def mesh_faces(m) -> list[list[int]]:
    off, idx = np.asarray(m.face_offsets), np.asarray(m.face_indices)
    return [idx[off[f]:off[f + 1]].tolist() for f in range(len(off) - 1)]


def file_non_manifold(faces: list[list[int]]) -> tuple[int, int]:
    """(edges with more than two faces, vertices whose faces do not form one
    consistently oriented fan) of a face list, by brute force."""
    directed = defaultdict(list)
    for fi, f in enumerate(faces):
        for a, b in zip(f, f[1:] + f[:1]):
            directed[(a, b)].append(fi)
    undirected = defaultdict(set)
    for (a, b), fs in directed.items():
        undirected[frozenset((a, b))].update(fs)
    nm_edges = sum(1 for fs in undirected.values() if len(fs) > 2)
    bad = set()
    for v in {v for f in faces for v in f}:
        at = [fi for fi, f in enumerate(faces) if v in f]
        fan = {at[0]}
        grown = True
        while grown:
            grown = False
            for fi in at:
                if fi in fan:
                    continue
                for e, fs in undirected.items():
                    if v in e and len(fs) == 2 and fi in fs and fs & fan:
                        fan.add(fi)
                        grown = True
        if len(fan) < len(at):
            bad.add(v)
        for e, fs in undirected.items():  # two faces on an edge at v, running it the same way
            a, b = tuple(e)
            if v in e and len(fs) == 2 and (len(directed[(a, b)]) == 2 or len(directed[(b, a)]) == 2):
                bad.add(v)
    return nm_edges, len(bad)


def ring(n: int, z: float = 0.0) -> list[tuple[float, float, float]]:
    return [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n), z) for k in range(n)]


# Two closed tetrahedra sharing vertex 0: a halfedge mesh needs vertex 0 twice.
BOWTIE_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
BOWTIE_F = tetrahedron(0, (1, 2, 3)) + tetrahedron(0, (4, 5, 6))
# Three triangles on the edge 0-1, the third running it as the first does.
FIN_V = [(0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0.5, -1, 0), (0.5, 0, 1)]
FIN_F = [[0, 1, 2], [1, 0, 3], [0, 1, 4]]
# A closed tetrahedron with its first face twice and two degenerate faces.
DUP_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
DUP_F = tetrahedron(0, (1, 2, 3)) + [tetrahedron(0, (1, 2, 3))[0], [1, 1, 2], [3, 2, 3]]
# Two triangles touching at vertex 0: two open fans, which a halfedge mesh holds as they are.
TOUCH_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0)]
TOUCH_F = [[0, 1, 2], [0, 3, 4]]

# name -> (vertices, faces, expected load_repairs)
CASES = {
    "bowtie": (BOWTIE_V, BOWTIE_F, {"split_vertices": 1, "dropped_faces": 0, "split_polygons": 0}),
    "fin": (FIN_V, FIN_F, {"split_vertices": 3, "dropped_faces": 0, "split_polygons": 0}),
    "duplicate": (DUP_V, DUP_F, {"split_vertices": 3, "dropped_faces": 2, "split_polygons": 0}),
    "touching": (TOUCH_V, TOUCH_F, {"split_vertices": 0, "dropped_faces": 0, "split_polygons": 0}),
}


def assert_info_is_the_mesh(m, info):
    assert info["vertices"] == m.n_vertices == len(m.points)
    assert info["faces"] == m.n_faces == len(m.face_offsets) - 1
    assert info["edges"] == m.n_edges
    ref = reference_info(np.asarray(m.points), mesh_faces(m))
    for key in ("vertices", "edges", "faces", "components", "boundary_loops"):
        assert info[key] == ref[key], key
    assert info["area"] == pytest.approx(ref["area"], rel=1e-12)


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("case", sorted(CASES))
def test_info_agrees_with_the_mesh_before_and_after_the_build(scene, tmp_path, caplog, fmt, case):
    V, F, repairs = CASES[case]
    path = write(tmp_path / f"{case}.{fmt}", WRITERS[fmt](V, F))
    m = scene.load(path)
    with caplog.at_level(logging.WARNING, logger="openflipper"):
        pending = m.info()
        assert pending["load_repairs"] == repairs
        assert_info_is_the_mesh(m, pending)
        assert m.info() == pending
        m.points[:, 0] += 1.0
        m.update(of.Update.GEOMETRY)
        moved = m.info()
    assert_info_is_the_mesh(m, moved)
    assert moved["vertices"] == pending["vertices"] and moved["load_repairs"] == repairs
    kept = [f for f in F if len(set(f)) == 3]
    assert (moved["non_manifold_edges"], moved["non_manifold_vertices"]) == file_non_manifold(kept)
    if case != "touching":
        assert moved["non_manifold_vertices"] > 0, "the build split vertices: the file's are non-manifold"
    warned = [r.getMessage() for r in caplog.records if "repaired" in r.getMessage()]
    if repairs["split_vertices"] or repairs["dropped_faces"]:
        (message,) = warned
        assert str(path) in message
        assert f"split_vertices={repairs['split_vertices']}" in message
        assert f"dropped_faces={repairs['dropped_faces']}" in message
    else:
        assert not warned


def test_manifold_file_answers_info_without_building(scene, tmp_path):
    path = write(tmp_path / "tet.off", off_text(DUP_V, tetrahedron(0, (1, 2, 3))))
    m = scene.load(path)
    info = m.info()
    assert not m.is_built, "a file the build keeps as it is answers from its arrays"
    assert info["vertices"] == m.n_vertices == 4 and info["genus"] == 0
    assert info["load_repairs"] == {"split_vertices": 0, "dropped_faces": 0, "split_polygons": 0}


@pytest.mark.parametrize("kind", ["binary", "ascii"])
def test_stl_with_shared_vertex_and_degenerate_facets(scene, tmp_path, kind):
    # As Debian's assimp Spider_binary.stl: corners welded by position, a
    # vertex shared by two closed fans, degenerate facets.
    F = BOWTIE_F + [[1, 2, 2], [3, 3, 3]]
    data = stl_binary(BOWTIE_V, F) if kind == "binary" else stl_ascii(BOWTIE_V, F)
    m = scene.load(write(tmp_path / "spider.stl", data))
    info = m.info()
    assert info["load_repairs"] == {"split_vertices": 1, "dropped_faces": 2, "split_polygons": 0}
    assert info["vertices"] == m.n_vertices == len(m.points) == 8
    assert info["faces"] == 8 and info["non_manifold_vertices"] == 1
    m.update(of.Update.GEOMETRY)
    assert m.info() == info


# --- polygons that repeat a vertex -----------------------------------------

def directed_edges(f):
    return set(zip(f, f[1:] + f[:1]))


def write_polygon(tmp_path, fmt, V, polygon):
    return write(tmp_path / f"poly.{fmt}", WRITERS[fmt](V, [polygon]))


@pytest.mark.parametrize("fmt", FORMATS)
def test_repeated_quad_keeps_one_quad(scene, tmp_path, caplog, fmt):
    # A 1000-corner face 1 2 3 4 1 2 3 4 ...: the quad, once.
    V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    with caplog.at_level(logging.WARNING, logger="openflipper"):
        m = scene.load(write_polygon(tmp_path, fmt, V, [0, 1, 2, 3] * 250))
        assert mesh_faces(m) == [[0, 1, 2, 3]]
    assert m.info()["load_repairs"] == {"split_vertices": 0, "dropped_faces": 0, "split_polygons": 1}
    assert m.info()["area"] == pytest.approx(1.0)
    assert any("split_polygons=1" in r.getMessage() for r in caplog.records)


@pytest.mark.parametrize("fmt", FORMATS)
def test_lightwave_polygon_is_split_into_simple_polygons(scene, tmp_path, fmt):
    # A 64-gon over 62 vertices (1-based: f 1 .. 30 32 31 33 .. 62 32 31), as
    # LightWave writes: split at the repeated corners, no vertex lost.
    corners = list(range(30)) + [31, 30] + list(range(32, 62)) + [31, 30]
    assert len(corners) == 64 and len(set(corners)) == 62
    m = scene.load(write_polygon(tmp_path, fmt, ring(62), corners))
    faces = mesh_faces(m)
    n_file = 62
    # Split copies (the pieces share the edge 32 -> 31 in the same direction) point back to file vertices.
    split = m.info()["load_repairs"]["split_vertices"]
    assert m.n_vertices == n_file + split
    source = {}
    P = np.asarray(m.points)
    for v in range(m.n_vertices):
        (match,) = [w for w in range(n_file) if np.array_equal(P[v], P[w])]
        source[v] = match
    file_faces = [[source[v] for v in f] for f in faces]
    assert len(faces) >= 2
    for f in file_faces:
        assert len(set(f)) == len(f) >= 3, "every piece is a simple polygon"
        assert directed_edges(f) <= directed_edges(corners), "pieces follow the polygon's own edges"
    assert {v for f in file_faces for v in f} == set(corners)
    assert sum(len(f) for f in file_faces) == 64
    assert m.info()["load_repairs"]["split_polygons"] == 1


@pytest.mark.parametrize("fmt", FORMATS)
def test_split_polygon_triangulated_on_request(scene, tmp_path, fmt):
    corners = [0, 1, 2, 3, 0, 4, 5]  # two polygons through vertex 0: a quad and a triangle
    V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (-1, 0, 0), (-1, -1, 0)]
    m = scene.load(write_polygon(tmp_path, fmt, V, corners), force_triangles=True)
    assert isinstance(m, of.TriangleMesh)
    assert m.n_faces == 3
    assert m.info()["area"] == pytest.approx(1.0 + 0.5)


# --- Blender 2.4x PLY headers ------------------------------------------------

BLENDER_LINE = "Created by Blender3D 247 - www.blender.org, source file: 'cube.blend'"


@pytest.mark.parametrize("writer", [ply_ascii, ply_binary], ids=["ascii", "binary"])
def test_blender_header_line_is_read_as_a_comment(scene, tmp_path, caplog, writer):
    V, F = DUP_V, tetrahedron(0, (1, 2, 3))
    path = write(tmp_path / "blender.ply", writer(V, F, extra=[BLENDER_LINE, "another bare line"]))
    with caplog.at_level(logging.WARNING, logger="openflipper"):
        m = scene.load(path)
    assert (m.n_vertices, m.n_faces) == (4, 4)
    assert np.allclose(m.points, V)
    warned = [r.getMessage() for r in caplog.records if "comment" in r.getMessage()]
    assert len(warned) == 1, warned
    assert str(path) in warned[0] and "Created by Blender3D 247" in warned[0] and "2 header lines" in warned[0]


def test_unknown_header_line_after_an_element_is_still_an_error(tmp_path):
    text = ply_ascii(DUP_V, tetrahedron(0, (1, 2, 3))).decode().replace(
        "property float y\n", "property float y\nCreated by Blender3D 247\n")
    path = write(tmp_path / "late.ply", text)
    with pytest.raises(of.FileFormatError, match=r"late\.ply:line 6: .*Created"):
        of.Scene().load(path)


def test_clean_file_reports_no_repairs(scene, tmp_path):
    # A file without repairs has none reported, and no warning.
    path = write(tmp_path / "quad.obj", obj_text([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [[0, 1, 2, 3]]))
    m = scene.load(path)
    assert m.info()["load_repairs"] == {"split_vertices": 0, "dropped_faces": 0, "split_polygons": 0}

"""m.info() against an independent pure-Python implementation and against
the counts published in ../shared/data/README.md."""
from __future__ import annotations

from collections import defaultdict

import numpy as np
import pytest

import openflipper as of


def reference_info(V: np.ndarray, faces: list[list[int]]) -> dict:
    """Straightforward dictionary-based topology statistics."""
    parent = list(range(len(V)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    edge_faces = defaultdict(list)
    for fi, f in enumerate(faces):
        for a, b in zip(f, f[1:] + f[:1]):
            edge_faces[(min(a, b), max(a, b))].append(fi)
        for a in f[1:]:
            parent[find(a)] = find(f[0])
    referenced = {v for f in faces for v in f}
    components = len({find(v) for v in referenced})
    boundary = [e for e, fs in edge_faces.items() if len(fs) == 1]
    bparent = {}

    def bfind(x):
        bparent.setdefault(x, x)
        while bparent[x] != x:
            x = bparent[x]
        return x

    for a, b in boundary:
        bparent[bfind(a)] = bfind(b)
    loops = len({bfind(v) for e in boundary for v in e})
    nm_edges = sum(1 for fs in edge_faces.values() if len(fs) > 2)
    area = 0.0
    for f in faces:
        p0 = V[f[0]]
        for k in range(1, len(f) - 1):
            area += 0.5 * np.linalg.norm(np.cross(V[f[k]] - p0, V[f[k + 1]] - p0))
    chi = len(referenced) - len(edge_faces) + len(faces)
    return {"vertices": len(V), "edges": len(edge_faces), "faces": len(faces), "components": components,
            "boundary_loops": loops, "non_manifold_edges": nm_edges, "area": area, "chi": chi}


SMALL = ["decimated-knight.off", "bunny.off", "blobby_3cc.off", "bones.off", "truck.obj", "beetle.obj",
         "suzanne.obj", "torus_quad.off", "spot_control_mesh.obj", "mesh_with_border.off", "fertility.off",
         "elephant-with-holes.off", "horse_quad.obj"]


@pytest.mark.parametrize("name", SMALL)
def test_info_matches_reference(data_dir, name):
    scene = of.Scene()
    m = scene.load(data_dir / "meshes" / name)
    info = m.info()
    # info() is the mesh as built (a non-manifold file's vertices split): the reference reads its arrays.
    off, idx = np.asarray(m.face_offsets), np.asarray(m.face_indices)
    ref = reference_info(np.asarray(m.points), [idx[off[f]:off[f + 1]].tolist() for f in range(len(off) - 1)])
    for key in ("vertices", "edges", "faces", "components", "boundary_loops"):
        assert info[key] == ref[key], (key, info[key], ref[key])
    assert info["area"] == pytest.approx(ref["area"], rel=1e-9)
    if info["genus"] is not None:
        assert 2 * ref["components"] - ref["chi"] - ref["boundary_loops"] == 2 * info["genus"]
    # The file's own connectivity, read independently, against the statistics of its arrays; its
    # non-manifold edges are what info() reports (the mesh itself cannot hold them).
    V, faces = _read_faces(data_dir / "meshes" / name)
    file_ref, file_info = reference_info(V, faces), _file_info(V, faces)
    for key in ("vertices", "edges", "faces", "components", "boundary_loops", "non_manifold_edges"):
        assert file_info[key] == file_ref[key], (key, file_info[key], file_ref[key])
    assert info["non_manifold_edges"] == file_ref["non_manifold_edges"]
    assert info["vertices"] - info["load_repairs"]["split_vertices"] == file_ref["vertices"]


def _file_info(V, faces) -> dict:
    offsets = np.cumsum([0] + [len(f) for f in faces])
    return of._core.mesh_info_from_arrays(V, np.array([i for f in faces for i in f], dtype=np.int64), offsets)


def _read_faces(path):
    """Minimal OBJ/OFF face reader (independent of openflipper's readers)."""
    text = path.read_text(errors="replace")
    if path.suffix == ".obj":
        V, F = [], []
        for line in text.splitlines():
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                V.append([float(x) for x in t[1:4]])
            elif t[0] == "f":
                F.append([int(x.split("/")[0]) - 1 if int(x.split("/")[0]) > 0 else len(V) + int(x.split("/")[0])
                          for x in t[1:]])
        return np.array(V), F
    tokens = [tok for line in text.splitlines() for tok in line.split("#")[0].split()]
    assert tokens[0].endswith("OFF")
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    V = np.array(tokens[pos:pos + 3 * nv], dtype=float).reshape(nv, 3)
    pos += 3 * nv
    F = []
    for _ in range(nf):
        k = int(tokens[pos])
        F.append([int(x) for x in tokens[pos + 1:pos + 1 + k]])
        pos += 1 + k
    return V, F


# Published counts (../shared/data/README.md): file -> (boundary loops, components, nm edges, genus).
PUBLISHED = {
    "rocker-arm.off": (0, 1, 0, 1),
    "fertility.off": (0, 1, 0, 4),
    "3holes.off": (0, 1, 0, 3),
    "truck.obj": (144, 50, 54, None),
    "beetle.obj": (23, 2, 47, None),
    "elephant-with-holes.off": (106, 1, 0, None),
    "blobby_3cc.off": (4, 3, 0, None),
    "bones.off": (0, 26, 0, None),
    "camelhead.off": (1, 1, 0, None),
}


@pytest.mark.parametrize("name", sorted(PUBLISHED))
def test_info_matches_published_counts(data_dir, name):
    # Published for the files: the statistics of the file's arrays, and of the mesh where the build keeps them.
    loops, comps, nm, genus = PUBLISHED[name]
    file_info = _file_info(*_read_faces(data_dir / "meshes" / name))
    assert (file_info["boundary_loops"], file_info["components"], file_info["non_manifold_edges"]) == (loops, comps, nm)
    info = of.Scene().load(data_dir / "meshes" / name).info()
    assert info["non_manifold_edges"] == nm
    if info["load_repairs"]["split_vertices"] == 0:
        assert (info["boundary_loops"], info["components"]) == (loops, comps)
    if genus is not None:
        assert info["genus"] == file_info["genus"] == genus


def test_closed_volume_matches_trimesh(data_dir):
    import trimesh

    path = data_dir / "meshes" / "armadillo.obj"
    info = of.Scene().load(path).info()
    ref = trimesh.load(path, process=False, force="mesh")
    assert info["volume"] == pytest.approx(abs(ref.volume), rel=1e-9)
    assert info["area"] == pytest.approx(ref.area, rel=1e-9)
    assert info["genus"] == 0 and info["boundary_loops"] == 0


def test_open_mesh_has_no_volume(data_dir):
    assert of.Scene().load(data_dir / "meshes" / "camelhead.off").info()["volume"] is None


def test_vertex_count_of_truck_counts_the_mesh_and_its_repairs(data_dir):
    # The build splits non-manifold vertices to keep OpenMesh manifold;
    # info() reports the mesh's vertices and how many of them are copies.
    scene = of.Scene()
    m = scene.load(data_dir / "meshes" / "truck.obj")
    info = m.info()
    assert info["vertices"] == m.n_vertices == len(m.points)
    assert info["load_repairs"]["split_vertices"] == m.n_vertices - 2956 > 0
    assert info["non_manifold_vertices"] > 0

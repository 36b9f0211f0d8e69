"""repair: constructed broken meshes (soups, flipped faces, needles, caps)
checked against numpy brute force; normals against numpy for each weighting."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import openflipper as of


def arrays(m):
    return np.array(m.points, copy=True), np.array(m.faces, copy=True)


def heights_and_edges(V, F):
    """Per face: smallest height and shortest edge (numpy)."""
    P = V[F]
    e = np.linalg.norm(P - np.roll(P, -1, axis=1), axis=-1)
    area2 = np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    return area2 / e.max(1), e.min(1)


def signed_volume(V, F):
    return np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6


def test_soup_merges_to_a_closed_cube(scene):
    c = scene.plugins.primitives.cube()
    V, F = arrays(c)
    soup = scene.add(of.TriangleMesh.from_arrays(V[F].reshape(-1, 3), np.arange(3 * len(F), dtype=np.int32).reshape(-1, 3)))
    assert soup.info()["boundary_loops"] == 12
    r = scene.plugins.repair.merge_duplicate_vertices(soup)
    assert r["merged_vertices"] == 36 - len(np.unique(V[F].reshape(-1, 3), axis=0)) == 28
    info = soup.info()
    assert (info["vertices"], info["faces"], info["boundary_loops"], info["genus"]) == (8, 12, 0, 0)
    assert info["volume"] == pytest.approx(1.0)


def test_merge_tolerance_and_duplicate_faces(scene):
    m = scene.plugins.primitives.sphere(subdivisions=2)
    V, F = arrays(m)
    rng = np.random.default_rng(2)
    # every vertex gets a jittered twin used by the second copy of the faces, plus an exact duplicate face
    V2 = np.concatenate([V, V + rng.uniform(-1e-7, 1e-7, V.shape)])
    F2 = np.concatenate([F, F + len(V), F[:1]])
    b = scene.add(of.TriangleMesh.from_arrays(V2, F2))
    r = scene.plugins.repair.merge_duplicate_vertices(b)  # exact: no vertex equal, one face twice
    assert (r["merged_vertices"], r["removed_faces"], b.n_faces) == (0, 1, 2 * len(F))
    r = scene.plugins.repair.merge_duplicate_vertices(b, tolerance=1e-6)
    assert r["merged_vertices"] == len(V) and r["removed_faces"] == len(F)
    assert np.array_equal(np.array(b.points), V) and np.array_equal(np.array(b.faces), F)
    assert b.info()["boundary_loops"] == 0
    scene.undo(b)
    scene.undo(b)
    assert b.n_faces == len(F2)
    assert scene.plugins.repair.merge_duplicate_vertices(m)["merged_vertices"] == 0 and scene.undo_count(m) == 0


def test_orientation_becomes_consistent_and_outward(scene):
    m = scene.plugins.primitives.sphere(subdivisions=2)
    V, F = arrays(m)
    flip = np.random.default_rng(0).random(len(F)) < 0.4
    F2 = F.copy()
    F2[flip] = F2[flip][:, ::-1]
    F2 = F2[:, ::-1]  # and then everything inside out: the majority is wrong
    b = scene.add(of.TriangleMesh.from_arrays(V, F2))
    assert b.n_vertices > len(V)  # the builder had to split vertices at the conflicts
    r = scene.plugins.repair.orient_faces(b)
    assert r["flipped_faces"] == (~flip).sum() and r["components"] == 1
    Vb, Fb = arrays(b)
    assert np.array_equal(Vb, V) and np.array_equal(Fb, F)
    assert b.info()["boundary_loops"] == 0 and signed_volume(Vb, Fb) > 0


def test_orientation_per_component_inward_kept_without_outward(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "two_spheres.obj")
    V, F = arrays(m)
    r = scene.plugins.repair.orient_faces(m, outward=False)
    assert r["flipped_faces"] == 0 and r["components"] == 2
    inside_out = scene.add(of.TriangleMesh.from_arrays(V, F[:, ::-1]))
    r = scene.plugins.repair.orient_faces(inside_out)
    assert r["flipped_faces"] == len(F) and signed_volume(*arrays(inside_out)) == pytest.approx(signed_volume(V, F))


def test_needles_are_collapsed_and_caps_flipped_keeping_the_mesh_closed(scene):
    m = scene.plugins.primitives.sphere(subdivisions=3)
    V, F = arrays(m)
    V[F[0, 1]] = V[F[0, 0]]  # a needle pair: both faces at edge (F0[0], F0[1]) lose their area
    # a cap: face (a, b, c) -> (a, m, c), (m, b, c) and the zero-area (a, b, m), m the midpoint of a-b
    a, b, c = F[100]
    V = np.concatenate([V, [(V[a] + V[b]) / 2]])
    mid = len(V) - 1
    F = np.concatenate([np.delete(F, 100, axis=0), [[a, mid, c], [mid, b, c], [a, b, mid]]])
    broken = scene.add(of.TriangleMesh.from_arrays(V, F))
    h, e = heights_and_edges(V, F)
    tol = 1e-8 * np.linalg.norm(V.max(0) - V.min(0))
    assert ((h <= tol) | (e <= tol)).sum() == 3
    r = scene.plugins.repair.remove_degenerate_faces(broken)
    assert (r["collapses"], r["flips"], r["deleted_faces"], r["remaining"]) == (1, 1, 0, 0)
    V1, F1 = arrays(broken)
    h, e = heights_and_edges(V1, F1)
    assert h.min() > tol and e.min() > tol
    info = broken.info()
    assert info["boundary_loops"] == 0 and info["non_manifold_edges"] == 0 and info["non_manifold_vertices"] == 0
    assert len(F1) == len(F) - 2  # the collapse removed the two needles, the flip kept the count
    assert info["volume"] == pytest.approx(signed_volume(V, F), rel=1e-12)


def numpy_normals(V, offsets, indices, weighting):
    vn = np.zeros_like(V)
    fn = []
    for f in range(len(offsets) - 1):
        ring = indices[offsets[f]:offsets[f + 1]]
        P = V[ring]
        newell = np.cross(P, np.roll(P, -1, axis=0)).sum(0)
        n = newell / np.linalg.norm(newell)
        fn.append(n)
        for i in range(len(ring)):
            if weighting == "uniform":
                w = 1.0
            elif weighting == "area":
                w = np.linalg.norm(newell) / 2
            else:
                x, y = P[(i + 1) % len(ring)] - P[i], P[i - 1] - P[i]
                w = np.arctan2(np.linalg.norm(np.cross(x, y)), x @ y)
            vn[ring[i]] += w * n
    return np.array(fn), vn / np.linalg.norm(vn, axis=1, keepdims=True)


@pytest.mark.parametrize("name", ["decimated-knight.off", "spot_control_mesh.obj"])
@pytest.mark.parametrize("weighting", ["uniform", "area", "angle"])
def test_normals_match_numpy_for_each_weighting(scene, data_dir, name, weighting):
    m = scene.load(data_dir / "meshes" / name)
    m.vertex_normals[:] = 0
    scene.plugins.repair.recompute_normals(m, weighting=weighting)
    fn, vn = numpy_normals(np.array(m.points), np.array(m.face_offsets), np.array(m.face_indices), weighting)
    assert np.abs(np.array(m.face_normals) - fn).max() < 1e-12
    assert np.abs(np.array(m.vertex_normals) - vn).max() < 1e-12


def test_weightings_differ_and_undo_restores_normals(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "decimated-knight.off")
    N0 = np.array(m.vertex_normals, copy=True)
    out = {}
    for w in ("uniform", "area", "angle"):
        scene.plugins.repair.recompute_normals(m, weighting=w)
        out[w] = np.array(m.vertex_normals, copy=True)
    assert np.abs(out["uniform"] - out["area"]).max() > 1e-3 and np.abs(out["area"] - out["angle"]).max() > 1e-3
    for _ in range(3):
        scene.undo(m)
    assert m.vertex_normals.tobytes() == N0.tobytes()


def test_bad_parameters_raise_and_change_nothing(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "decimated-knight.off")
    V0, F0 = arrays(m)
    with pytest.raises(ValueError, match="tolerance"):
        scene.plugins.repair.merge_duplicate_vertices(m, tolerance=-1.0)
    with pytest.raises(ValueError, match="weighting"):
        scene.plugins.repair.recompute_normals(m, weighting="cotan")
    with pytest.raises(ValueError, match="tolerance"):
        scene.plugins.repair.remove_degenerate_faces(m, tolerance=2.0)
    q = scene.load(data_dir / "meshes" / "torus_quad.off")
    with pytest.raises(ValueError, match="TriangleMesh"):
        scene.plugins.repair.remove_degenerate_faces(q)
    assert np.array_equal(np.array(m.points), V0) and np.array_equal(np.array(m.faces), F0)
    assert scene.undo_count(m) == scene.undo_count(q) == 0
    # a clean mesh: nothing to do, no undo step
    assert scene.plugins.repair.remove_degenerate_faces(m)["faces"] == len(F0) and scene.undo_count(m) == 0


def test_repairs_replay_from_the_log(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "pig.stl")
    scene.plugins.repair.merge_duplicate_vertices(m, tolerance=1e-4)
    scene.plugins.repair.orient_faces(m)
    other = of.Scene()
    other.replay(scene.script_log())
    assert np.array_equal(np.array(other.object(m.id).points), np.array(m.points))
    assert np.array_equal(np.array(other.object(m.id).faces), np.array(m.faces))


def test_orient_faces_keeps_each_corners_texcoord():
    """Per-corner texcoords (spot's seams) travel with their corners when faces are turned over."""
    s = of.Scene()
    m = s.load(Path(__file__).resolve().parents[1].parent / "shared" / "data" / "meshes" / "spot_triangulated.obj")
    F, uv = np.asarray(m.faces).copy(), m.corner_texcoords.reshape(-1, 3, 2).copy()
    F2, uv2 = F.copy(), uv.copy()
    F2[:100], uv2[:100] = F2[:100, ::-1], uv2[:100, ::-1]
    t = s.add(of.TriangleMesh.from_arrays(np.asarray(m.points), F2))
    t.set_corner_texcoords(uv2.reshape(-1, 2))
    assert s.plugins.repair.orient_faces(t)["flipped_faces"] == 100
    Fo, uvo = np.asarray(t.faces), t.corner_texcoords.reshape(-1, 3, 2)
    for f in range(len(F)):
        pairs = sorted(zip(Fo[f].tolist(), map(tuple, uvo[f].tolist())))
        assert pairs == sorted(zip(F[f].tolist(), map(tuple, uv[f].tolist()))), f
    assert np.array_equal(Fo, F)

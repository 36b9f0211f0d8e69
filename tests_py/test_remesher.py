"""Isotropic remeshing: edge lengths near the target, manifold output,
small Hausdorff distance to the input (meshcompare, itself tested against
brute force), boundaries and unselected parts kept, features kept."""
from __future__ import annotations

import time

import numpy as np
import pytest

import openflipper as of


def arrays(m):
    return np.array(m.points, copy=True), np.array(m.faces, copy=True)


def edge_lengths(m):
    V, F = arrays(m)
    E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    return np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)


def copy_of(scene, m):
    return scene.add(of.TriangleMesh.from_arrays(*arrays(m)))


def diagonal(m):
    lo, hi = m.bounding_box()
    return float(np.linalg.norm(np.subtract(hi, lo)))


def assert_manifold(m, boundary_loops=0, genus=0):
    info = m.info()
    assert info["non_manifold_edges"] == 0 and info["non_manifold_vertices"] == 0
    assert info["boundary_loops"] == boundary_loops and info["genus"] == genus and info["components"] == 1


def assert_lengths_near(m, L):
    rel = edge_lengths(m) / L
    assert abs(rel.mean() - 1) < 0.2
    assert np.mean(np.abs(rel - 1) <= 0.2) > 0.8  # most edges within +-20%


def test_bunny_reaches_target_length_close_to_the_input(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "bunny.off")
    ref = copy_of(scene, m)
    L = 0.01 * diagonal(m)
    r = scene.plugins.remesher.isotropic(m, edge_length=L, iterations=10)
    assert r["edge_length"] == L and r["faces"] == m.n_faces
    assert_lengths_near(m, L)
    assert_manifold(m)
    c = scene.plugins.meshcompare.compare(m, ref, samples=20000)
    assert c["hausdorff"] < 1.0 * L and c["mean"] < 0.05 * L
    assert m.info()["volume"] == pytest.approx(ref.info()["volume"], rel=0.02)


@pytest.mark.parametrize("factor", [0.5, 2.0])
def test_refining_and_coarsening_a_sphere(scene, factor):
    m = scene.plugins.primitives.sphere(subdivisions=3)
    L = factor * edge_lengths(m).mean()
    scene.plugins.remesher.isotropic(m, edge_length=L)
    assert_lengths_near(m, L)
    assert_manifold(m)
    assert np.abs(np.linalg.norm(np.array(m.points), axis=1) - 1).max() < 0.01  # on the input polyhedron
    assert (m.n_faces > 2000) == (factor < 1)


def test_boundary_vertices_stay(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "camelhead.off")
    V, F = arrays(m)
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    e, count = np.unique(E, axis=0, return_counts=True)
    boundary = np.unique(e[count == 1])
    L = 0.01 * diagonal(m)
    scene.plugins.remesher.isotropic(m, edge_length=L, iterations=5)
    assert_manifold(m, boundary_loops=1)
    out = {tuple(p) for p in np.array(m.points)}
    assert all(tuple(p) in out for p in V[boundary])


def test_selection_only_keeps_the_rest(scene):
    m = scene.plugins.primitives.sphere(subdivisions=3)
    V, F = arrays(m)
    m.selection.faces[:] = V[F][:, :, 2].min(axis=1) > 0  # the upper cap
    kept = {tuple(sorted(map(tuple, V[f]))) for f, sel in zip(F, m.selection.faces) if not sel}
    L = 0.5 * edge_lengths(m).mean()
    scene.plugins.remesher.isotropic(m, edge_length=L, selection_only=True)
    V1, F1 = arrays(m)
    after = {tuple(sorted(map(tuple, V1[f]))) for f in F1}
    assert kept <= after  # every unselected triangle is still there, unchanged
    sel = np.array(m.selection.faces)
    assert sel.sum() > 0 and all(tuple(sorted(map(tuple, V1[f]))) not in kept for f in F1[sel])
    assert np.mean(np.abs(edge_lengths(m) / L - 1) <= 0.2) > 0.5  # the refined cap holds most edges
    assert_manifold(m)


def test_feature_angle_keeps_sharp_edges(scene):
    ref = scene.plugins.primitives.cube(size=1.0)
    scene.plugins.subdivider.subdivide(ref, algorithm="longest_edge", max_edge_length=0.3, steps=10)
    results = {}
    for angle in (None, 45.0):
        m = copy_of(scene, ref)
        scene.plugins.remesher.isotropic(m, edge_length=0.1, feature_angle=angle)
        assert_manifold(m)
        results[angle] = scene.plugins.meshcompare.compare(m, ref, samples=20000)["hausdorff"]
    assert results[45.0] < 1e-9 < 0.01 < results[None]  # the box stays a box only with features


def test_undo_is_bit_identical_and_replay_reproduces(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "decimated-knight.off")
    V0, F0 = arrays(m)
    scene.plugins.remesher.isotropic(m, iterations=3)
    V1, F1 = arrays(m)
    other = of.Scene()
    other.replay(scene.script_log())
    assert other.object(m.id).points.tobytes() == V1.tobytes()
    scene.undo(m)
    assert m.points.tobytes() == V0.tobytes() and np.array_equal(np.array(m.faces), F0)


@pytest.mark.parametrize("kwargs, needs", [
    ({"edge_length": 0.0}, "edge_length must be positive"),
    ({"edge_length": -1.0}, "edge_length"),
    ({"edge_length": 1e-6}, "would make about"),
    ({"iterations": 0}, "iterations"),
    ({"selection_only": True}, "nothing is selected|no face or vertex is selected"),
    ({"feature_angle": 200.0}, "feature_angle"),
])
def test_bad_parameters_raise_and_change_nothing(scene, data_dir, kwargs, needs):
    m = scene.load(data_dir / "meshes" / "decimated-knight.off")
    V0, F0 = arrays(m)
    with pytest.raises(ValueError, match=needs):
        scene.plugins.remesher.isotropic(m, **kwargs)
    assert np.array_equal(np.array(m.points), V0) and np.array_equal(np.array(m.faces), F0)
    assert scene.undo_count(m) == 0


def test_poly_mesh_is_refused(scene, data_dir):
    q = scene.load(data_dir / "meshes" / "torus_quad.off")
    with pytest.raises(ValueError, match="TriangleMesh"):
        scene.plugins.remesher.isotropic(q)


def test_cancel_leaves_the_input_untouched(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "bunny.off")
    V0, F0 = arrays(m)
    n_log = len(scene.script_log())
    job = scene.plugins.remesher.isotropic(m, iterations=1000, background=True)
    deadline = time.monotonic() + 30
    while job.progress == 0 and time.monotonic() < deadline:
        time.sleep(0.005)
    assert 0 < job.progress < 1
    job.cancel()
    with pytest.raises(of.Cancelled):
        job.result()
    assert np.array_equal(np.array(m.points), V0) and np.array_equal(np.array(m.faces), F0)
    assert scene.undo_count(m) == 0 and len(scene.script_log()) == n_log

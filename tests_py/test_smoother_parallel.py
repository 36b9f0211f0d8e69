"""smoother.smooth, C0/C1: our parallel kernel (method='parallel', the default) gives OpenMesh's
JacobiLaplaceSmootherT (method='openmesh') bit for bit. preserve_features is covered by
tests_cpp/smoother_test.cpp (feature tags are not settable from Python)."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

MESHES = "meshes"


def noised(scene, V, F, seed, scale):
    V = V + np.random.default_rng(seed).normal(scale=scale, size=V.shape)
    return scene.add(of.TriangleMesh.from_arrays(V, F))


@pytest.fixture(scope="module")
def inputs(data_dir):
    """(V, F) pairs with > 2 * 8192 vertices, so the kernel runs in several parallel chunks: a noised
    sphere (closed), bunny and elephant-with-holes (boundaries) after two Loop steps, noised."""
    sc = of.Scene()
    out = {}
    s = sc.plugins.primitives.sphere(radius=1.0, subdivisions=6)
    out["sphere"] = (np.array(s.points), np.array(s.faces), 0.01)
    for name in ("bunny.off", "elephant-with-holes.off"):
        m = sc.load(data_dir / MESHES / name)
        sc.plugins.subdivider.subdivide(m, algorithm="loop", steps=2)
        diag = np.linalg.norm(np.subtract(*m.bounding_box()))
        out[name] = (np.array(m.points), np.array(m.faces), 2e-4 * diag)
    return out


def smooth_both(scene, V, F, noise, select=None, **kw):
    """The same noised input smoothed by both methods: (input, parallel, openmesh) point arrays."""
    res = []
    for method in ("parallel", "openmesh"):
        m = noised(scene, V, F, seed=7, scale=noise)
        if select is not None:
            m.selection.vertices = select
        V0 = np.array(m.points, copy=True)
        scene.plugins.smoother.smooth(m, method=method, progress=False, **kw)
        res.append(np.array(m.points))
    return V0, res[0], res[1]


def assert_bits_equal(a, b):
    assert a.shape == b.shape
    same = a.view(np.uint64) == b.view(np.uint64)
    assert same.all(), f"{(~same.all(axis=1)).sum()} of {len(a)} vertices differ, max |d| {np.abs(a - b).max()}"


@pytest.mark.parametrize("mesh", ["sphere", "bunny.off", "elephant-with-holes.off"])
@pytest.mark.parametrize("continuity", ["C0", "C1"])
@pytest.mark.parametrize("component", ["tangential", "normal", "tangential_normal"])
def test_parallel_matches_openmesh_bit_for_bit(scene, inputs, mesh, component, continuity):
    V, F, noise = inputs[mesh]
    V0, ours, om = smooth_both(scene, V, F, noise, iterations=4, component=component, continuity=continuity)
    assert_bits_equal(ours, om)
    assert np.abs(ours - V0).max() > 0.1 * noise  # it did smooth


@pytest.mark.parametrize("continuity", ["C0", "C1"])
@pytest.mark.parametrize("component", ["tangential", "normal", "tangential_normal"])
def test_selection_only_matches_openmesh(scene, inputs, component, continuity):
    V, F, noise = inputs["elephant-with-holes.off"]
    sel = np.random.default_rng(3).random(len(V)) < 0.6
    V0, ours, om = smooth_both(scene, V, F, noise, select=sel, iterations=3, component=component,
                               continuity=continuity, selection_only=True)
    assert_bits_equal(ours, om)
    moved = np.any(ours != V0, axis=1)
    assert moved.any() and not moved[~sel].any()


@pytest.mark.parametrize("mesh", ["sphere", "elephant-with-holes.off"])
@pytest.mark.parametrize("continuity", ["C0", "C1"])
@pytest.mark.parametrize("component", ["tangential", "normal", "tangential_normal"])
def test_max_distance_matches_openmesh(scene, inputs, mesh, component, continuity):
    V, F, noise = inputs[mesh]
    V0, ours, om = smooth_both(scene, V, F, noise, iterations=5, component=component, continuity=continuity,
                               max_distance=0.3 * noise)
    assert_bits_equal(ours, om)
    if component != "tangential":  # the bound is OpenMesh's, along the initial normals; ignored for tangential
        m = noised(scene, V, F, seed=7, scale=noise)
        m.update_normals()
        along = np.abs(np.einsum("ij,ij->i", ours - V0, np.array(m.vertex_normals)))
        assert along.max() <= 0.3 * noise * (1 + 1e-9) and along.max() > 0.29 * noise


def test_selection_and_max_distance_together(scene, inputs):
    V, F, noise = inputs["bunny.off"]
    sel = np.zeros(len(V), bool)
    sel[: len(V) // 2] = True
    _, ours, om = smooth_both(scene, V, F, noise, select=sel, iterations=3, continuity="C1",
                              selection_only=True, max_distance=0.2 * noise)
    assert_bits_equal(ours, om)


def test_c0_matches_a_numpy_jacobi_step(scene, inputs):
    """Independent of OpenMesh: one C0 step, both components, is p + 0.5 (mean of the neighbours - p)
    for the interior vertices (uniform weights); boundary vertices stay."""
    V, F, noise = inputs["elephant-with-holes.off"]
    m = noised(scene, V, F, seed=7, scale=noise)
    P = np.array(m.points, copy=True)
    scene.plugins.smoother.smooth(m, iterations=1, progress=False)
    E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    total, count = np.zeros_like(P), np.zeros(len(P))
    for a, b in ((0, 1), (1, 0)):
        np.add.at(total, E[:, a], P[E[:, b]])
        np.add.at(count, E[:, a], 1)
    expect = P + 0.5 * (total / count[:, None] - P)
    # boundary vertices: on an edge with one face
    FE = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    ue, n = np.unique(FE, axis=0, return_counts=True)
    boundary = np.zeros(len(P), bool)
    boundary[ue[n == 1].ravel()] = True
    assert boundary.any()
    expect[boundary] = P[boundary]
    assert np.abs(np.array(m.points) - expect).max() < 1e-12 * np.abs(P).max()


def test_method_parameter(scene, inputs):
    V, F, noise = inputs["sphere"]
    m = noised(scene, V, F, seed=1, scale=noise)
    with pytest.raises(ValueError, match="method"):
        scene.plugins.smoother.smooth(m, method="fast")
    scene.plugins.smoother.smooth(m, iterations=2, method="openmesh", continuity="C2")  # C2: ours either way
    assert any("method='openmesh'" in line for line in scene.script_log())


@pytest.mark.parametrize("continuity", ["C0", "C1"])
@pytest.mark.parametrize("component", ["tangential", "normal", "tangential_normal"])
def test_isolated_vertex_matches_openmesh_and_stays(scene, component, continuity):
    s = scene.plugins.primitives.sphere(radius=1.0, subdivisions=3)
    V = np.vstack([np.array(s.points), [[5.0, 5.0, 5.0]]])  # the last vertex is in no face
    V0, ours, om = smooth_both(scene, V, np.array(s.faces), 0.01, iterations=3, component=component,
                               continuity=continuity, max_distance=0.002)
    assert_bits_equal(ours, om)
    assert np.array_equal(ours[-1], V0[-1]) and not np.array_equal(ours[:-1], V0[:-1])


@pytest.mark.parametrize("method", ["parallel", "openmesh"])
def test_zero_iterations_and_the_empty_mesh(scene, method):
    s = scene.plugins.primitives.sphere(radius=1.0, subdivisions=3)
    V0 = np.array(s.points, copy=True)
    scene.plugins.smoother.smooth(s, iterations=0, method=method)
    assert np.array_equal(np.array(s.points), V0)
    e = scene.add(of.TriangleMesh())
    for continuity in ("C0", "C1"):
        scene.plugins.smoother.smooth(e, continuity=continuity, component="tangential", method=method)
    assert e.n_vertices == 0

"""decimater.decimate(method='sweeps'): threshold sweeps over the edges (sweep_decimater.h) against the
independent reference of the same quadrics in a heap of vertices (method='heap', placement='optimal'), and
the properties the sweep must keep: exact counts, manifold output, locks, orientation. (Our inline halfedge
collapse is compared with OpenMesh's own in tests_cpp/decimater_test.cpp.)"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

MESHES = "meshes"


def arrays(m):
    return np.array(m.points, copy=True), np.array(m.faces, copy=True)


def face_normals(V, F):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


@pytest.mark.parametrize("name, faces", [("bunny.off", 1000), ("camelhead.off", 800), ("fandisk.obj", 1000),
                                         ("elephant-with-holes.off", 1500)])
def test_sweeps_error_close_to_the_heap(scene, data_dir, name, faces):
    """The sweep order costs little against always taking the cheapest collapse: mean distance (meshcompare,
    samples both ways) within 30% of the heap's, Hausdorff within 50%, exact count, manifold, same boundary
    loops (elephant-with-holes: 106 of them)."""
    err = {}
    for method in ("heap", "sweeps"):
        m = scene.load(data_dir / MESHES / name)
        ref = scene.add(of.TriangleMesh.from_arrays(*arrays(m)))
        loops = m.info()["boundary_loops"]
        r = scene.plugins.decimater.decimate(m, faces=faces, method=method, placement="optimal")
        # (the heap, as OpenMesh's DecimaterT, may overshoot by the second face of an inner collapse)
        assert r["faces"] == m.n_faces and (m.n_faces == faces if method == "sweeps" else faces - 1 <= m.n_faces <= faces)
        info = m.info()
        assert info["non_manifold_edges"] == 0 and info["non_manifold_vertices"] == 0
        assert info["boundary_loops"] == loops
        err[method] = scene.plugins.meshcompare.compare(m, ref, samples=50000)
    assert err["sweeps"]["mean"] < 1.3 * err["heap"]["mean"]
    assert err["sweeps"]["hausdorff"] < 1.5 * err["heap"]["hausdorff"]


def test_sweeps_keeps_orientation(scene, data_dir):
    """prevent_flips (the default): every face of the result faces the way the input surface does where it
    lies (the normal of the nearest input face centroid), on fandisk's sharp edges decimated 86x; without
    the flip test some faces turn over there (so the measure can see a flip)."""
    agree = {}
    for prevent in (True, False):
        m = scene.load(data_dir / MESHES / "fandisk.obj")
        V0, F0 = arrays(m)
        scene.plugins.decimater.decimate(m, faces=150, method="sweeps", prevent_flips=prevent)
        V1, F1 = arrays(m)
        C0, C1 = V0[F0].mean(axis=1), V1[F1].mean(axis=1)
        N0, N1 = face_normals(V0, F0), face_normals(V1, F1)
        nearest = np.array([np.argmin(((C0 - c) ** 2).sum(axis=1)) for c in C1])
        agree[prevent] = ((N1 * N0[nearest]).sum(axis=1) > 0).mean()
    assert agree[True] == 1.0 and agree[False] < 0.99


def test_sweeps_counts_targets_and_locks_on_a_larger_mesh(scene, data_dir):
    """Many passes (a subdivided mesh, ~112k faces): exact vertex target, every locked vertex kept in place,
    the vertex count reached also when only a few edges are left to collapse."""
    m = scene.load(data_dir / MESHES / "bunny.off")
    scene.plugins.subdivider.subdivide(m, steps=2)
    m.selection.vertices[::5] = True
    V0, _ = arrays(m)
    locked = set(map(tuple, V0[::5]))
    target = len(locked) + 500  # nearly everything else goes
    r = scene.plugins.decimater.decimate(m, vertices=target, method="sweeps", lock_selected=True)
    assert r["vertices"] == m.n_vertices == target
    V1, _ = arrays(m)
    assert locked <= set(map(tuple, V1))
    assert m.info()["non_manifold_edges"] == 0

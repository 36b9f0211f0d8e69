"""Hole filling: no boundary left on real meshes with holes, manifold and
topologically sound afterwards, plausible patch areas, a punched sphere
restored close to the original, single loops by vertex or halfedge."""
from __future__ import annotations

import time

import numpy as np
import pytest

import openflipper as of


def arrays(m):
    return np.array(m.points, copy=True), np.array(m.faces, copy=True)


def boundary_loops(F):
    """Boundary loops (lists of vertex indices) from the directed boundary edges (numpy/python)."""
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    directed = {tuple(e) for e in E}
    nxt = {}
    for a, b in E:
        if (b, a) not in directed:
            nxt.setdefault(b, []).append(a)  # the boundary runs opposite to the face edges
    loops, seen = [], set()
    for start in list(nxt):
        for first in nxt[start]:
            if (start, first) in seen:
                continue
            loop, a, b = [start], start, first
            while (a, b) not in seen:
                seen.add((a, b))
                loop.append(b)
                a, b = b, nxt[b][0] if len(nxt[b]) == 1 else nxt[b][len(loop) % len(nxt[b])]
            loops.append(loop[:-1])
    return loops


def punched_sphere(scene, holes=5, radius=0.3, seed=1):
    m = scene.plugins.primitives.sphere(subdivisions=4)
    V, F = arrays(m)
    centers = V[np.random.default_rng(seed).choice(len(V), holes, replace=False)]
    keep = np.ones(len(F), bool)
    for c in centers:
        keep &= np.linalg.norm(V[F].mean(1) - c, axis=1) > radius
    return m, scene.add(of.TriangleMesh.from_arrays(V, F[keep]))


@pytest.mark.parametrize("name, genus", [("elephant-with-holes.off", 3), ("camelhead.off", 0)])
def test_real_meshes_are_closed_and_manifold(scene, data_dir, name, genus):
    m = scene.load(data_dir / "meshes" / name)
    before = m.info()
    V0, F0 = arrays(m)
    flat = scene.load(data_dir / "meshes" / name)
    scene.plugins.holefiller.fill_all_holes(flat, refine=False, fair=False)
    r = scene.plugins.holefiller.fill_all_holes(m)
    info = m.info()
    assert r["filled"] == before["boundary_loops"] == len(boundary_loops(F0)) and r["failed"] == 0
    assert info["boundary_loops"] == 0 and len(boundary_loops(np.array(m.faces))) == 0
    assert info["non_manifold_edges"] == 0 and info["non_manifold_vertices"] == 0
    assert info["components"] == 1 and info["genus"] == before["genus"] == genus
    assert info["volume"] is not None and info["volume"] > 0  # closed and oriented outward
    # the old vertices stay where they were, the old faces stay
    assert np.array_equal(np.array(m.points)[:len(V0)], V0)
    assert {tuple(f) for f in F0} <= {tuple(f) for f in np.array(m.faces)}
    # plausible patches: faired areas within a factor 2 of the flat minimum-weight triangulation's
    added, added_flat = info["area"] - before["area"], flat.info()["area"] - before["area"]
    assert 0.5 * added_flat < added < 2.0 * added_flat
    assert r["added_faces"] == m.n_faces - len(F0) and r["added_vertices"] == m.n_vertices - len(V0)


def test_faired_patches_restore_a_punched_sphere(scene):
    ref, m = punched_sphere(scene)
    flat = scene.add(of.TriangleMesh.from_arrays(*arrays(m)))
    loops = len(boundary_loops(np.array(m.faces)))
    n_before = m.n_vertices
    assert loops >= 3
    assert scene.plugins.holefiller.fill_all_holes(m)["filled"] == loops
    scene.plugins.holefiller.fill_all_holes(flat, refine=False, fair=False)
    d = scene.plugins.meshcompare.compare(m, ref, samples=20000)
    d_flat = scene.plugins.meshcompare.compare(flat, ref, samples=20000)
    assert d["hausdorff"] < 0.25 * d_flat["hausdorff"] and d["hausdorff"] < 0.01
    assert m.info()["area"] == pytest.approx(ref.info()["area"], rel=2e-3)
    # the patches are refined to about the surrounding edge length
    V, F = arrays(m)
    new = np.arange(len(V)) >= n_before
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    inner = new[E[:, 0]] & new[E[:, 1]]
    Vr, Fr = arrays(ref)
    L = np.linalg.norm(Vr[Fr[:, 0]] - Vr[Fr[:, 1]], axis=1).mean()
    assert inner.sum() > 100 and abs(np.linalg.norm(V[E[inner, 0]] - V[E[inner, 1]], axis=1).mean() / L - 1) < 0.3


def test_fill_one_loop_by_vertex_or_halfedge(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "ChineseDragon-10kv.off")
    loops = boundary_loops(np.array(m.faces))
    assert len(loops) == 2
    r = scene.plugins.holefiller.fill_hole(m, vertex=int(loops[0][0]))
    assert r["filled"] == 1 and m.info()["boundary_loops"] == 1
    remaining = boundary_loops(np.array(m.faces))
    assert sorted(remaining[0]) == sorted(loops[1])
    # a halfedge of the remaining loop: OpenMesh numbers the two halfedges of edge e as 2e and 2e + 1;
    # either may be given (the boundary one or its twin)
    F = np.array(m.faces)
    e = m.edge_index(int(remaining[0][0]), int(remaining[0][1]))
    assert e >= 0
    assert scene.plugins.holefiller.fill_hole(m, halfedge=2 * e + 1)["filled"] == 1
    assert m.info()["boundary_loops"] == 0 and len(F) < m.n_faces


def test_max_edges_leaves_big_loops_open(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "elephant-with-holes.off")
    sizes = [len(l) for l in boundary_loops(np.array(m.faces))]
    r = scene.plugins.holefiller.fill_all_holes(m, max_edges=10)
    assert r["filled"] == sum(s <= 10 for s in sizes) and r["left_open"] == sum(s > 10 for s in sizes) > 0
    assert m.info()["boundary_loops"] == r["left_open"]


def test_touching_holes_at_a_non_manifold_vertex(scene):
    g = scene.plugins.primitives.plane(x_segments=6, y_segments=6)
    V, F = arrays(g)
    i, j = 14, 29  # two inner triangles sharing only a vertex (see the assert)
    assert len(set(F[i]) & set(F[j])) == 1
    m = scene.add(of.TriangleMesh.from_arrays(V, np.delete(F, [i, j], axis=0)))
    assert m.info()["non_manifold_vertices"] == 1 and m.info()["boundary_loops"] == 2
    r = scene.plugins.holefiller.fill_all_holes(m, max_edges=3)  # the outer border (24 edges) stays
    info = m.info()
    assert r["filled"] == 2 and info["boundary_loops"] == 1 and info["non_manifold_vertices"] == 0
    assert np.array_equal(np.array(m.points), V) and m.n_faces == len(F)


def test_undo_replay_and_bad_parameters(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "camelhead.off")
    V0, F0 = arrays(m)
    inner = int(np.setdiff1d(np.arange(len(V0)), np.concatenate(boundary_loops(F0)))[0])
    for kwargs, err, needs in [({}, ValueError, "exactly one"), ({"vertex": 1, "halfedge": 1}, ValueError, "exactly one"),
                               ({"vertex": inner}, ValueError, "not on a boundary"),
                               ({"vertex": 10**7}, IndexError, "out of range"), ({"halfedge": -1}, IndexError, "out of range")]:
        with pytest.raises(err, match=needs):
            scene.plugins.holefiller.fill_hole(m, **kwargs)
    with pytest.raises(ValueError, match="max_edges"):
        scene.plugins.holefiller.fill_all_holes(m, max_edges=2)
    assert scene.undo_count(m) == 0 and np.array_equal(np.array(m.points), V0)
    scene.plugins.holefiller.fill_all_holes(m)
    V1 = np.array(m.points, copy=True)
    other = of.Scene()
    other.replay(scene.script_log())
    assert other.object(m.id).points.tobytes() == V1.tobytes()
    scene.undo(m)
    assert m.points.tobytes() == V0.tobytes() and np.array_equal(np.array(m.faces), F0)
    closed = scene.plugins.primitives.sphere()
    assert scene.plugins.holefiller.fill_all_holes(closed)["filled"] == 0 and scene.undo_count(closed) == 0
    q = scene.load(data_dir / "meshes" / "inspired_mesh_quads_Conjugate.off")
    with pytest.raises(ValueError, match="TriangleMesh"):
        scene.plugins.holefiller.fill_all_holes(q)


def test_cancel_leaves_the_input_untouched(scene):
    _, m = punched_sphere(scene, holes=200, radius=0.08, seed=3)
    V0, F0 = arrays(m)
    job = scene.plugins.holefiller.fill_all_holes(m, background=True)
    deadline = time.monotonic() + 30
    while job.progress == 0 and not job.done() and time.monotonic() < deadline:
        time.sleep(0.001)
    job.cancel()
    with pytest.raises(of.Cancelled):
        job.result()
    assert np.array_equal(np.array(m.points), V0) and np.array_equal(np.array(m.faces), F0)
    assert scene.undo_count(m) == 0

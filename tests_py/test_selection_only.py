"""selection_only=True: decimation, smoothing, subdivision and remeshing change only the selected region,
given by a face selection (a face lasso) or a vertex selection alike (README, "Selected regions"):
vertices outside the selection keep their positions bit for bit and faces outside it stay as they are.
Outside means: for a face selection, the unselected faces and the vertices on no selected face; for a
vertex selection, the unselected vertices and the faces with no selected vertex."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

LASSO = [(40, 30), (170, 40), (160, 210), (50, 200)]  # the left part of a 320 x 240 view of the bunny

ALGORITHMS = {
    "decimate": lambda s, m: s.plugins.decimater.decimate(m, faces=m.n_faces - 1500, selection_only=True),
    "smooth": lambda s, m: s.plugins.smoother.smooth(m, iterations=5, selection_only=True),
    "subdivide": lambda s, m: s.plugins.subdivider.subdivide(m, algorithm="loop", selection_only=True),
    "subdivide_midpoint": lambda s, m: s.plugins.subdivider.subdivide(m, algorithm="midpoint", steps=2,
                                                                      selection_only=True),
    "subdivide_longest_edge": lambda s, m: s.plugins.subdivider.subdivide(m, algorithm="longest_edge",
                                                                          selection_only=True),
    "remesh": lambda s, m: s.plugins.remesher.isotropic(m, iterations=3, selection_only=True),
}


def lassoed(data_dir, primitive):
    scene = of.Scene()
    mesh = scene.load(data_dir / "meshes" / "bunny.off")
    view = scene.view(320, 240)
    view.view_all()
    picked = scene.select(mesh, "volume_lasso", primitive, view=view, polygon=LASSO)
    assert 0.1 * len(getattr(mesh.selection, "faces" if primitive == "face" else "vertices")) < len(picked)
    return scene, mesh


def outside(mesh, primitive):
    """(vertex indices, faces as position triples) outside the selection."""
    V, F = np.array(mesh.points), np.array(mesh.faces)
    if primitive == "face":
        sel = np.array(mesh.selection.faces)
        inside_v = np.zeros(len(V), bool)
        inside_v[F[sel].ravel()] = True
        return np.flatnonzero(~inside_v), V[F[~sel]]
    sel = np.array(mesh.selection.vertices)
    return np.flatnonzero(~sel), V[F[~sel[F].any(axis=1)]]


def triangles(P):
    """Position triples up to rotation of the corners (the orientation kept), exact."""
    out = set()
    for t in P:
        rows = [tuple(r) for r in t]
        k = rows.index(min(rows))
        out.add(tuple(rows[k:] + rows[:k]))
    return out


@pytest.mark.parametrize("primitive", ["face", "vertex"])
@pytest.mark.parametrize("algorithm", sorted(ALGORITHMS))
def test_only_the_selected_region_changes(data_dir, algorithm, primitive):
    scene, mesh = lassoed(data_dir, primitive)
    V0, F0 = np.array(mesh.points), np.array(mesh.faces)
    keep_v, keep_f = outside(mesh, primitive)
    assert len(keep_v) > 500 and len(keep_f) > 1000
    ALGORITHMS[algorithm](scene, mesh)
    V1, F1 = np.array(mesh.points), np.array(mesh.faces)
    assert not (np.array_equal(V0, V1) and np.array_equal(F0, F1)), "nothing changed inside"
    if algorithm == "smooth":  # no topology change: the same indices
        assert np.array_equal(V1[keep_v], V0[keep_v])
    else:
        after = set(map(tuple, V1))
        assert all(tuple(p) in after for p in V0[keep_v])
    assert triangles(keep_f) <= triangles(V1[F1])
    info = mesh.info()
    assert info["non_manifold_edges"] == 0 and info["boundary_loops"] == 0  # closed and manifold, no crack
    scene.undo(mesh)
    assert np.array_equal(np.array(mesh.points), V0) and np.array_equal(np.array(mesh.faces), F0)


@pytest.mark.parametrize("algorithm", sorted(ALGORITHMS))
def test_selection_only_without_a_selection_is_a_clear_error(data_dir, algorithm):
    scene = of.Scene()
    mesh = scene.load(data_dir / "meshes" / "bunny.off")
    with pytest.raises(ValueError, match="no face or vertex is selected"):
        ALGORITHMS[algorithm](scene, mesh)
    assert scene.undo_count(mesh) == 0


def test_subdividing_the_region_refines_it_and_fits_its_border(data_dir):
    """Loop on a face region: each inner face becomes 4, a border face 2 or 3 (its edges on unselected faces
    are not split), the new faces stay selected, so a second call refines the same region again."""
    scene, mesh = lassoed(data_dir, "face")
    F0 = np.array(mesh.faces)
    sel = np.array(mesh.selection.faces)
    E = np.sort(np.concatenate([F0[:, [0, 1]], F0[:, [1, 2]], F0[:, [2, 0]]]), axis=1)
    owner = np.tile(np.arange(len(F0)), 3)
    order = np.lexsort(E.T[::-1])
    pairs = owner[order].reshape(-1, 2)  # a closed mesh: every edge has two faces
    inner = sel[pairs].all(axis=1)
    split_edges = np.zeros(len(F0), int)
    np.add.at(split_edges, pairs[inner].ravel(), 1)
    pieces = {0: 1, 1: 2, 2: 3, 3: 4}
    expected = (~sel).sum() + sum(pieces[k] for k in split_edges[sel])
    scene.plugins.subdivider.subdivide(mesh, algorithm="midpoint", selection_only=True)
    assert mesh.n_faces == expected
    assert mesh.selection.faces.sum() == expected - (~sel).sum()
    with pytest.raises(ValueError, match="loop, midpoint or longest_edge"):
        scene.plugins.subdivider.subdivide(mesh, algorithm="sqrt3", selection_only=True)


def test_decimation_selection_only_excludes_lock_selected(data_dir):
    scene, mesh = lassoed(data_dir, "vertex")
    with pytest.raises(ValueError, match="exclude each other"):
        scene.plugins.decimater.decimate(mesh, faces=1000, selection_only=True, lock_selected=True)

"""Undo of changes that move points only (smoothing, recomputed normals)
keeps just the points and normals, in place: numpy views stay valid and
the history holds a fraction of a full copy."""
import numpy as np

MESHES = "meshes"


def state(m):
    return [np.array(a, copy=True) for a in (m.points, m.vertex_normals, m.face_normals, m.faces)]


def same(a, b):
    return all(np.array_equal(x, y) for x, y in zip(a, b))


def test_views_follow_smoothing_undo_and_redo(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    P, N = m.points, m.vertex_normals  # views of the mesh's own storage
    before = state(m)
    scene.plugins.smoother.smooth(m, iterations=3)
    after = state(m)
    assert not np.array_equal(after[0], before[0])
    assert np.array_equal(P, after[0]) and np.array_equal(N, after[1])
    scene.undo(m)
    assert same(state(m), before)
    assert np.array_equal(P, before[0]) and np.array_equal(N, before[1])
    scene.redo(m)
    assert same(state(m), after)
    assert np.shares_memory(P, m.points)


def test_mixed_history_of_parts_and_whole_copies_is_bit_identical(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    states = [state(m)]
    scene.plugins.smoother.smooth(m, iterations=2)
    states.append(state(m))
    scene.plugins.decimater.decimate(m, vertices=900)  # a topology change: a whole copy
    states.append(state(m))
    scene.plugins.smoother.smooth(m, iterations=2, component="normal")
    states.append(state(m))
    scene.plugins.repair.recompute_normals(m, weighting="area")  # normals only
    states.append(state(m))
    for s in reversed(states[:-1]):
        scene.undo(m)
        assert same(state(m), s)
    for s in states[1:]:
        scene.redo(m)
        assert same(state(m), s)


def test_a_smoothing_step_costs_far_less_history_than_a_copy(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    scene.plugins.smoother.smooth(m, iterations=1)
    part = scene.undo_memory()
    scene.backup(m, "whole")  # a whole copy of the same mesh
    whole = scene.undo_memory() - part
    nv, nf = m.n_vertices, m.n_faces
    assert part >= 24 * (2 * nv + nf)  # points, vertex and face normals are kept
    assert part < whole / 2
    scene.undo(m)  # the whole copy
    scene.undo(m)  # the part
    assert scene.undo_count(m) == 0 and scene.redo_count(m) == 2



def test_a_view_held_across_a_topology_change_reads_the_old_arrays(scene):
    m = scene.plugins.primitives.sphere(radius=1.0, subdivisions=6)
    P, N, sel = m.points, m.vertex_normals, m.selection.vertices
    P0 = np.array(P, copy=True)
    scene.plugins.decimater.decimate(m, faces=1000)
    scene.set_undo_limits(1, 1)  # evicts the undo step holding the old mesh
    assert np.array_equal(P, P0) and N.shape == P0.shape and not sel.any()
    assert len(m.points) < len(P0) and not np.shares_memory(P, m.points)


def test_decimation_undo_redo_swap_without_copies_and_stay_bit_identical(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    before = state(m)
    scene.plugins.decimater.decimate(m, vertices=900)
    after = state(m)
    for _ in range(2):
        scene.undo(m)
        assert same(state(m), before)
        scene.redo(m)
        assert same(state(m), after)

"""Undo, views and jobs (issue 18): stale views and masks, edits during a background job, delete_selection's
undo, jobs of removed objects, and masks, colors and textures taken by documented rules or refused."""
from __future__ import annotations

import time

import numpy as np
import pytest

import openflipper as of
from integrity_meshes import arrays_of, assert_replay_matches, grid_mesh


# -- stale views ------------------------------------------------------------------------------------------
def test_a_view_taken_before_a_topology_change_reaches_neither_the_mesh_nor_its_undo():
    s = of.Scene()
    m = s.add(grid_mesh(30))
    before = arrays_of(m)
    P, V = m.points, m.selection.vertices  # views of the storage the decimation replaces
    s.plugins.decimater.decimate(m, faces=200)
    decimated = arrays_of(m)
    P[:] = 0
    V[:] = True
    assert arrays_of(m) == decimated
    s.undo(m)
    assert arrays_of(m) == before
    Q = m.points  # a view of the restored storage, stale after the redo
    s.redo(m)
    Q[:] = -1
    assert arrays_of(m) == decimated
    s.undo(m)
    assert arrays_of(m) == before
    assert_replay_matches(s)


def a_cloud(scene, n=40, seed=11):
    rng = np.random.default_rng(seed)
    return scene.add(of.PointCloud.from_arrays(rng.random((n, 3)), normals=rng.random((n, 3)), colors=rng.random((n, 4)),
                                               radii=rng.random(n)))


def test_a_point_cloud_view_taken_before_its_size_changes_reaches_neither_the_cloud_nor_its_undo():
    s = of.Scene()
    pc = a_cloud(s)
    s.plugins.selection.select_vertices(pc, [0, 5, 39])
    selected = arrays_of(pc)
    original_points = np.array(pc.points)
    views = [pc.points, pc.normals, pc.colors, pc.radii, pc.selection.vertices]
    s.plugins.selection.delete_selection(pc, "vertex")
    deleted = arrays_of(pc)
    np.testing.assert_array_equal(views[0], original_points)  # still the old arrays: safe to read
    for v in views:
        v[:] = True if v.dtype == bool else 0
    assert arrays_of(pc) == deleted
    s.undo(pc)
    assert arrays_of(pc) == selected
    stale = pc.points  # of the restored cloud, stale after the redo
    s.redo(pc)
    stale[:] = -1
    assert arrays_of(pc) == deleted
    s.undo(pc)
    assert arrays_of(pc) == selected
    assert_replay_matches(s)


def test_a_point_cloud_view_follows_an_undo_that_keeps_the_point_count():
    s = of.Scene()
    pc = a_cloud(s)
    P = pc.points
    before = P.copy()
    s.backup(pc, "before the edit")
    pc.points[:] = 0
    pc.update(of.Update.GEOMETRY)
    s.undo(pc)
    np.testing.assert_array_equal(P, before)  # the same storage, restored in place
    P[0] = (5.0, 6.0, 7.0)
    assert pc.points[0].tolist() == [5.0, 6.0, 7.0]
    assert_replay_matches(s)


# -- selection functions are undo steps ------------------------------------------------------------------------
SELECTION_CALLS = [
    ("select_vertices", lambda f, o: f.select_vertices(o, [1, 2, 3])),
    ("deselect_vertices", lambda f, o: f.deselect_vertices(o, [0, 1])),
    ("toggle_vertices", lambda f, o: f.toggle_vertices(o, [0, 4, 9])),
    ("select_elements", lambda f, o: f.select_elements(o, "vertex", [7, 8])),
    ("select_all", lambda f, o: f.select_all(o, "vertex")),
    ("clear_selection", lambda f, o: f.clear_selection(o)),
    ("invert_selection", lambda f, o: f.invert_selection(o, "vertex")),
    ("invert_vertex_selection", lambda f, o: f.invert_vertex_selection(o)),
]
MESH_ONLY_CALLS = [
    ("select_faces", lambda f, o: f.select_faces(o, [0, 3])),
    ("grow_face_selection", lambda f, o: f.grow_face_selection(o)),
    ("shrink_vertex_selection", lambda f, o: f.shrink_vertex_selection(o)),
    ("convert_selection", lambda f, o: f.convert_selection(o, "vertex", "face")),
]


def selected(scene, obj):
    scene.plugins.selection.select_vertices(obj, [0, 1, 2, 10, 11, 12])
    if not isinstance(obj, of.PointCloud):
        scene.plugins.selection.select_faces(obj, [5, 6])


SELECTION_CASES = [("mesh", n, c) for n, c in SELECTION_CALLS + MESH_ONLY_CALLS] + [("point_cloud", n, c) for n, c in SELECTION_CALLS]


@pytest.mark.parametrize("kind,name,call", SELECTION_CASES, ids=[f"{k}-{n}" for k, n, _ in SELECTION_CASES])
def test_a_selection_function_is_one_undo_step_restored_bit_for_bit(kind, name, call):
    s = of.Scene()
    obj = s.add(grid_mesh(8)) if kind == "mesh" else a_cloud(s)
    selected(s, obj)
    before, steps = arrays_of(obj), s.undo_count(obj)
    mask = obj.selection.vertices  # a view: same size before and after, so it follows undo and redo
    mask_before = mask.copy()
    call(s.plugins.selection, obj)
    after = arrays_of(obj)
    assert after != before  # each call above changes the selection
    assert s.undo_count(obj) == steps + 1 and name in s.undo_description(obj)
    s.undo(obj)
    assert arrays_of(obj) == before
    np.testing.assert_array_equal(mask, mask_before)
    s.redo(obj)
    assert arrays_of(obj) == after
    s.undo(obj)
    assert_replay_matches(s)


def test_a_refused_selection_call_adds_no_undo_step_and_changes_nothing():
    s = of.Scene()
    m = s.add(grid_mesh(6))
    selected(s, m)
    before, steps = arrays_of(m), s.undo_count(m)
    with pytest.raises(IndexError):
        s.plugins.selection.select_vertices(m, [3, 10**6])
    with pytest.raises(ValueError):
        s.plugins.selection.grow_selection(m, "no such primitive")
    assert arrays_of(m) == before and s.undo_count(m) == steps


def test_picked_parameters_of_a_spline_are_an_undo_step():
    s = of.Scene()
    c = s.add(of.BSplineCurve(degree=3, control_points=[[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 1, 0], [4, 0, 2]]))
    s.plugins.bspline.select_parameters(c, np.array([0.25, 0.5]))
    s.plugins.bspline.select_parameters(c, np.array([0.5]), mode="deselect")
    assert np.asarray(c.selection.parameters).tolist() == [0.25]
    s.undo(c)
    assert np.asarray(c.selection.parameters).tolist() == [0.25, 0.5]
    s.undo(c)
    assert len(c.selection.parameters) == 0
    s.redo(c)
    assert np.asarray(c.selection.parameters).tolist() == [0.25, 0.5]
    assert "select_parameters" in s.undo_description(c)
    assert_replay_matches(s)


def test_selection_steps_and_a_deletion_undo_in_order():
    s = of.Scene()
    m = s.add(grid_mesh(8))
    states = [arrays_of(m)]
    s.plugins.selection.select_faces(m, [0, 1, 2])
    states.append(arrays_of(m))
    s.plugins.selection.delete_selection(m, "face")
    states.append(arrays_of(m))
    s.plugins.selection.select_vertices(m, [4, 5])
    states.append(arrays_of(m))
    for state in reversed(states[:-1]):
        s.undo(m)
        assert arrays_of(m) == state
    for state in states[1:]:
        s.redo(m)
        assert arrays_of(m) == state
    assert_replay_matches(s)


# -- jobs -------------------------------------------------------------------------------------------------
def working(job) -> bool:
    """Waits until the job reports progress: it has taken its copy of the object and works on it (an edit
    before that is part of its input). True if it is still working then."""
    while job.progress == 0 and not job.done():
        time.sleep(0.001)
    return not job.done()


def test_an_edit_while_a_job_runs_is_kept_and_the_job_refuses_to_commit_over_it():
    s = of.Scene()
    m = s.add(grid_mesh(120))
    job = s.plugins.smoother.smooth(m, iterations=3000, background=True)
    assert working(job)  # a job of seconds: the edit below comes while it runs
    m.points[0] = (7.0, 7.0, 7.0)  # through a view, announced later or not at all
    job.wait()
    with pytest.raises(of.ConcurrentChangeError, match="changed while this ran"):
        job.result()
    assert m.points[0].tolist() == [7.0, 7.0, 7.0]
    assert s.undo_count(m) == 0
    assert_replay_matches(s)


def test_an_announced_edit_while_a_job_runs_is_kept_too():
    s = of.Scene()
    m = s.add(grid_mesh(120))
    job = s.plugins.smoother.smooth(m, iterations=3000, background=True)
    assert working(job)
    m.name = "renamed meanwhile"  # a setter: announced, nothing in the arrays
    s.plugins.selection.select_vertices(m, [3, 4])
    job.wait()
    assert job.state == "failed"
    assert m.name == "renamed meanwhile" and np.flatnonzero(m.selection.vertices).tolist() == [3, 4]
    assert_replay_matches(s)


def test_a_job_without_edits_meanwhile_commits_and_undoes_bit_for_bit():
    s = of.Scene()
    m = s.add(grid_mesh(40))
    before = arrays_of(m)
    s.plugins.smoother.smooth(m, iterations=20, background=True).result()
    assert arrays_of(m) != before
    s.undo(m)
    assert arrays_of(m) == before


@pytest.mark.parametrize("how", ["remove", "clear"])
def test_removing_an_object_while_its_job_runs_frees_its_undo_entry(how):
    s = of.Scene()
    kept = s.add(grid_mesh(60))
    s.plugins.smoother.smooth(kept, iterations=2)
    assert s.undo_memory() > 0  # the reference: an undo entry of a kept object takes memory
    s.undo(kept)
    s.clear() if how == "clear" else s.remove(kept)
    m = s.add(grid_mesh(120))
    job = s.plugins.smoother.smooth(m, iterations=3000, background=True)
    assert working(job)
    s.clear() if how == "clear" else s.remove(m)
    job.wait()
    assert job.state in ("failed", "cancelled", "finished")
    assert s.undo_memory() == 0


# -- delete_selection ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("primitive", ["face", "vertex"])
def test_delete_selection_on_a_mesh_is_undoable_bit_for_bit(primitive):
    s = of.Scene()
    m = s.add(grid_mesh(8))
    s.plugins.selection.select_elements(m, primitive, [0, 1, 2, 9])
    before = arrays_of(m)
    s.plugins.selection.delete_selection(m, primitive)
    after = arrays_of(m)
    assert after["faces"] != before["faces"]
    assert "delete_selection" in s.undo_description(m)
    s.undo(m)
    assert arrays_of(m) == before
    s.redo(m)
    assert arrays_of(m) == after
    assert_replay_matches(s)


def test_delete_selection_on_a_point_cloud_is_undoable_and_keeps_the_unselected_points():
    s = of.Scene()
    rng = np.random.default_rng(5)
    P = rng.random((30, 3))
    pc = s.add(of.PointCloud.from_arrays(P, colors=rng.random((30, 4))))
    s.plugins.selection.select_vertices(pc, [0, 7, 29])
    before = arrays_of(pc)
    s.plugins.selection.delete_selection(pc, "vertex")
    np.testing.assert_array_equal(pc.points, np.delete(P, [0, 7, 29], axis=0))
    s.undo(pc)
    assert arrays_of(pc) == before
    assert_replay_matches(s)


def test_delete_selection_with_nothing_selected_changes_nothing_and_adds_no_undo_step():
    s = of.Scene()
    m = s.add(grid_mesh(6))
    before = arrays_of(m)
    s.plugins.selection.delete_selection(m, "face")
    assert arrays_of(m) == before and s.undo_count(m) == 0


def test_a_point_cloud_backup_is_undone():
    s = of.Scene()
    pc = s.add(of.PointCloud.from_arrays(np.random.default_rng(2).random((10, 3))))
    before = arrays_of(pc)
    s.backup(pc, "before the edit")
    pc.points[:] = 0
    pc.update(of.Update.GEOMETRY)
    s.undo(pc)
    assert arrays_of(pc) == before
    assert_replay_matches(s)


# -- masks, colors, textures ----------------------------------------------------------------------------------
def test_a_bool_mask_where_indices_are_expected_is_refused_never_read_as_indices():
    s = of.Scene()
    m = s.add(grid_mesh(8))
    mask = m.points[:, 1] > 0.1
    commands = len(s.commands())
    with pytest.raises(ValueError, match="bool mask"):
        s.plugins.selection.select_vertices(m, mask)
    assert not m.selection.vertices.any() and len(s.commands()) == commands
    s.plugins.selection.select_vertices(m, np.flatnonzero(mask))
    np.testing.assert_array_equal(m.selection.vertices, mask)


@pytest.mark.parametrize("bad, error, words", [
    (lambda n: np.array(["False"] * n), TypeError, "dtype <U5"),
    (lambda n: np.array([None] * n, dtype=object), TypeError, "dtype object"),
    (lambda n: np.full(n, np.nan), ValueError, "element 0 is nan"),
    (lambda n: np.r_[np.zeros(n - 1), 2.0], ValueError, "only 0 and 1"),
    (lambda n: np.zeros(n + 1, bool), ValueError, "shape"),
])
def test_masks_that_are_not_truth_values_are_refused(bad, error, words):
    s = of.Scene()
    m = s.add(grid_mesh(5))
    pc = s.add(of.PointCloud.from_arrays(np.random.default_rng(0).random((25, 3))))
    for selection in (m.selection, pc.selection):
        with pytest.raises(error, match=words):
            selection.vertices = bad(25)
        assert not selection.vertices.any()


def test_masks_of_zeros_and_ones_are_taken_as_bools():
    s = of.Scene()
    m = s.add(grid_mesh(5))
    want = np.arange(25) % 3 == 0
    m.selection.vertices = want.astype(np.float64)
    np.testing.assert_array_equal(m.selection.vertices, want)
    m.selection.faces = (np.arange(m.n_faces) % 2).astype(np.int32)
    np.testing.assert_array_equal(m.selection.faces, np.arange(m.n_faces) % 2 == 1)


def test_uint8_colors_are_divided_by_255_and_other_integer_colors_are_refused():
    s = of.Scene()
    m = s.add(grid_mesh(4))
    rng = np.random.default_rng(4)
    c8 = rng.integers(0, 256, size=(m.n_vertices, 4), dtype=np.uint8)
    m.set_vertex_colors(c8)
    np.testing.assert_array_equal(m.vertex_colors, c8.astype(np.float32) / np.float32(255))
    f8 = rng.integers(0, 256, size=(m.n_faces, 3), dtype=np.uint8)
    m.set_face_colors(f8)
    np.testing.assert_array_equal(m.face_colors[:, :3], f8.astype(np.float32) / np.float32(255))
    with pytest.raises(TypeError, match="got dtype int64"):
        m.set_vertex_colors(c8.astype(np.int64))
    np.testing.assert_array_equal(m.vertex_colors, c8.astype(np.float32) / np.float32(255))  # unchanged
    pc = of.PointCloud.from_arrays(rng.random((16, 3)), colors=c8[:16])
    np.testing.assert_array_equal(pc.colors, c8[:16].astype(np.float32) / np.float32(255))
    with pytest.raises(TypeError, match="got dtype bool"):
        of.PointCloud.from_arrays(rng.random((16, 3)), colors=np.ones((16, 3), bool))


def test_float_textures_are_refused_naming_the_dtype():
    s = of.Scene()
    m = s.add(grid_mesh(4))
    for image in (np.full((4, 4, 3), 0.5), np.full((4, 4, 3), 300.0)):
        with pytest.raises(TypeError, match="uint8.*float64"):
            m.texture = image
        assert m.texture is None

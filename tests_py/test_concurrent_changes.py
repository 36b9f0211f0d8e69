"""Background jobs beside other changes: changes of one object apply in
turn (none is lost), and the script log keeps what the Python thread does
while a job runs, so replaying it reproduces the scene."""
import numpy as np
import pytest

import openflipper as of


def test_two_background_jobs_on_one_object_both_apply(scene):
    m = scene.plugins.primitives.sphere(radius=1.0, subdivisions=5)
    n = m.n_faces
    dec = scene.plugins.decimater.decimate(m, faces=n // 4, background=True, progress=False)
    sub = scene.plugins.subdivider.subdivide(m, algorithm="loop", steps=1, background=True, progress=False)
    dec.result()
    sub.result()
    # Either order, but both: decimated then subdivided (n) or subdivided then decimated (n // 4).
    assert m.n_faces in (n, n // 4)
    assert scene.undo_count(m) == 2
    other = of.Scene()
    other.replay(scene.script_log())
    assert np.array_equal(np.array(other.object(m.id).points), np.array(m.points))


def test_changes_made_while_a_job_runs_are_logged(scene):
    m = scene.plugins.primitives.sphere(radius=1.0, subdivisions=5)
    cube = scene.plugins.primitives.cube(size=1.0)
    job = scene.plugins.smoother.smooth(m, iterations=100000, background=True, progress=False)
    added, during = [], 0
    while len(added) < 20:
        running = not job.done()
        added.append(scene.add(of.TriangleMesh.from_arrays(np.eye(3), np.array([[0, 1, 2]]))))
        cube.selection.vertices = np.arange(cube.n_vertices) < len(added)
        during += running and not job.done()
    assert during > 0  # some changes were made while the job ran
    job.cancel()
    with pytest.raises(of.Cancelled):
        job.result()
    lines = scene.script_log()
    assert sum("scene.add(" in line for line in lines) == len(added)
    other = of.Scene()
    other.replay(lines)
    assert np.array_equal(np.array(other.object(m.id).points), np.array(m.points))
    assert np.array_equal(np.array(other.object(cube.id).selection.vertices), np.array(cube.selection.vertices))
    assert all(other.contains(a.id) for a in added)


def test_undo_waits_for_the_running_change(scene):
    m = scene.plugins.primitives.sphere(radius=1.0, subdivisions=5)
    before = np.array(m.points, copy=True)
    job = scene.plugins.smoother.smooth(m, iterations=100, background=True, progress=False)
    while job.progress == 0 and not job.done():
        pass
    scene.undo(m)  # undoes the smoothing, once it is in
    job.result()
    assert scene.script_log()[-2:] == [scene.script_log()[-2], f"scene.undo(scene.object({m.id}))"]
    assert "smoother.smooth" in scene.script_log()[-2]
    assert np.array_equal(np.array(m.points), before)
    assert scene.redo_count(m) == 1

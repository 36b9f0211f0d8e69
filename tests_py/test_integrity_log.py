"""The log replays what happened, and only that (issue 18). The items of the issue are covered in
test_recorder.py (setters recorded after success, a failed add with a mesh parent, backup, every writable view,
update(GEOMETRY) normals, replay into a non-empty scene, plug-in names that are not identifiers, names and paths);
these are the cases of writes made on one thread while a call runs on another."""
from __future__ import annotations

import time

import numpy as np

import openflipper as of
from integrity_meshes import assert_replay_matches, grid_mesh


def working(job) -> bool:
    """Waits until the job reports progress (it has copied its input); True if it still runs then."""
    while job.progress == 0 and not job.done():
        time.sleep(0.001)
    return not job.done()


def test_a_write_to_another_object_while_a_job_runs_is_recorded_not_absorbed_by_the_jobs_command():
    s = of.Scene()
    smoothed, other = s.add(grid_mesh(120)), s.add(grid_mesh(5))
    view = other.points
    job = s.plugins.smoother.smooth(smoothed, iterations=3000, background=True)
    assert working(job)
    view[0] = (9.0, 9.0, 9.0)  # no command of this thread follows before the job's
    job.result()
    writes = [c for c in s.commands() if c.op == "write"]
    assert len(writes) == 1 and writes[0].params["name"] == "points"
    np.testing.assert_array_equal(writes[0].params["value"], other.points)
    assert_replay_matches(s)


def test_a_write_while_a_failing_job_runs_is_recorded_too():
    s = of.Scene()
    m = s.add(grid_mesh(120))
    job = s.plugins.smoother.smooth(m, iterations=3000, background=True)
    assert working(job)
    m.points[5] = (3.0, 3.0, 3.0)  # makes the job refuse its result
    job.wait()
    assert job.state == "failed"
    assert [c.op for c in s.commands()][-1] == "write"
    assert_replay_matches(s)

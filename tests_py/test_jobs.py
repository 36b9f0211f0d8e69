"""Jobs: background calls, progress, cancel, exceptions."""
from __future__ import annotations

import time

import numpy as np
import pytest

import openflipper as of


def big_sphere(scene, data_dir):
    return scene.load(data_dir / "meshes" / "bunny.off")


def test_background_job_returns_handle_and_result(scene, data_dir):
    m = big_sphere(scene, data_dir)
    job = scene.plugins.decimater.decimate(m, vertices=1000, background=True)
    assert isinstance(job, of.jobs.Job)
    r = job.result()
    assert r["vertices"] == 1000 and job.state == "finished" and job.progress == 1.0
    assert m.n_vertices == 1000


def test_cancel_mid_job_leaves_the_input_untouched(scene, data_dir):
    m = big_sphere(scene, data_dir)
    V0, F0 = np.array(m.points, copy=True), np.array(m.faces, copy=True)
    n_log = len(scene.script_log())
    job = scene.plugins.smoother.smooth(m, iterations=100000, background=True)
    deadline = time.monotonic() + 30
    while job.progress == 0 and time.monotonic() < deadline:
        time.sleep(0.01)
    assert 0 < job.progress < 1
    job.cancel()
    with pytest.raises(of.Cancelled):
        job.result()
    assert job.state == "cancelled"
    assert np.array_equal(np.array(m.points), V0) and np.array_equal(np.array(m.faces), F0)
    assert scene.undo_count(m) == 0 and len(scene.script_log()) == n_log


def test_job_exceptions_are_reraised(scene, data_dir):
    m = big_sphere(scene, data_dir)
    job = scene.plugins.decimater.decimate(m, vertices=10**7, background=True)
    with pytest.raises(ValueError, match="above the current count"):
        job.result()
    assert job.state == "failed"


def test_progress_events_reach_subscribers(scene, data_dir):
    m = big_sphere(scene, data_dir)
    seen = []
    scene.subscribe("JobProgress", seen.append)
    scene.plugins.subdivider.subdivide(m, steps=2, background=True).wait()
    scene.process_events()
    assert seen and seen[-1]["progress"] == 1.0 and seen[-1]["stage"] == "done"
    assert all(0 <= e["progress"] <= 1 for e in seen)


def test_blocking_call_with_progress_bar(scene, data_dir, capsys):
    m = big_sphere(scene, data_dir)
    r = scene.plugins.decimater.decimate(m, vertices=2000, progress=True)
    assert r["vertices"] == 2000

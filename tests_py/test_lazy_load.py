"""Loaded meshes build their halfedge structure on first use: what a
pending mesh answers (face count, bounding box, info) equals what the built
mesh answers, everything else builds it first, and the build's warnings
come when it runs."""
from __future__ import annotations

import logging
import threading
from pathlib import Path

import numpy as np
import pytest

import openflipper as of

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"
MESHES = sorted(p for p in (DATA / "meshes").glob("*") if p.suffix in {".obj", ".off", ".ply", ".stl"})


@pytest.mark.parametrize("path", MESHES, ids=lambda p: p.name)
def test_pending_answers_equal_the_built_mesh(path):
    scene = of.Scene()
    pending = scene.load(path)
    assert not pending.is_built
    answers = (pending.n_faces, scene.bounding_box(), pending.info())
    # info() describes the mesh as built: it answers from the arrays when the
    # build keeps them as they are, and builds first when it splits vertices.
    info = answers[2]
    needs_build = info["non_manifold_vertices"] > 0 or info["non_manifold_edges"] > 0
    assert pending.is_built == needs_build, "counts, box and info build only a mesh whose build changes the file"
    assert (info["load_repairs"]["split_vertices"] > 0) <= needs_build
    assert info["vertices"] == pending.n_vertices
    built = scene.load(path)
    built.n_vertices  # builds
    assert built.is_built
    assert built.n_faces == answers[0]
    assert built.info() == answers[2]
    scene.remove(pending)
    assert np.allclose(scene.bounding_box(), answers[1])
    # the lazily built mesh equals the other one, element for element
    pending = scene.load(path)
    assert np.array_equal(pending.points, built.points)
    assert np.array_equal(pending.face_indices, built.face_indices)
    assert np.array_equal(pending.vertex_normals, built.vertex_normals)
    assert pending.n_edges == built.n_edges


def test_everything_else_builds_first():
    scene = of.Scene()
    m = scene.load(DATA / "meshes" / "bunny.off")
    p = m.points
    assert m.is_built
    assert p.shape == (m.n_vertices, 3)
    assert np.shares_memory(p, m.points)
    m2 = scene.load(DATA / "meshes" / "bunny.off")
    assert m2.selection.vertices.shape == (m2.n_vertices,)
    m3 = scene.load(DATA / "meshes" / "bunny.off")
    scene.plugins.smoother.smooth(m3, iterations=1)  # a plug-in call
    assert m3.is_built
    assert not np.array_equal(m3.points, m2.points)
    scene.undo(m3)
    assert np.array_equal(m3.points, m2.points)


def test_build_warnings_come_when_it_runs(caplog):
    # truck.obj is non-manifold: the build splits vertices and says so
    scene = of.Scene()
    with caplog.at_level(logging.WARNING, logger="openflipper"):
        m = scene.load(DATA / "meshes" / "truck.obj")
        m.n_faces
        assert not any("non-manifold" in r.getMessage() for r in caplog.records)
        info = m.info()  # builds: only the build knows the vertices it splits
    (warning,) = [r.getMessage() for r in caplog.records if "non-manifold" in r.getMessage()]
    split = info["load_repairs"]["split_vertices"]
    assert f"truck.obj: repaired while building the mesh (info()['load_repairs']): split_vertices={split}" in warning
    assert info["vertices"] == m.n_vertices == 2956 + split  # the file's vertices and the split copies


def test_concurrent_first_uses_build_once():
    scene = of.Scene()
    m = scene.load(DATA / "meshes" / "horse.ply")
    views, errors = [], []

    def take():
        try:
            views.append(m.points)
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=take) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert all(np.shares_memory(v, views[0]) for v in views)
    assert views[0].shape == (m.n_vertices, 3)


def test_removed_pending_mesh_raises():
    scene = of.Scene()
    m = scene.load(DATA / "meshes" / "cow.ply")
    scene.remove(m)
    with pytest.raises(of.ObjectDeletedError):
        m.n_faces
    with pytest.raises(of.ObjectDeletedError):
        m.points


def test_script_log_replay_of_a_pending_load(tmp_path):
    scene = of.Scene()
    m = scene.load(DATA / "meshes" / "fandisk.obj")
    replayed = of.Scene()
    replayed.replay(scene.script_log())
    (r,) = replayed.objects
    assert not r.is_built
    assert np.array_equal(r.points, m.points)


def test_build_in_a_job_while_python_asks(caplog):
    # The job's first use builds (and warns: truck.obj is non-manifold)
    # while this thread, holding the GIL, asks the pending mesh questions.
    scene = of.Scene()
    m = scene.load(DATA / "meshes" / "truck.obj")
    with caplog.at_level(logging.WARNING, logger="openflipper"):
        job = scene.plugins.smoother.smooth(m, iterations=2, background=True)
        counts = {m.n_faces for _ in range(200)}
        job.result()
    assert counts == {m.n_faces}
    assert m.is_built
    assert any("non-manifold input" in r.getMessage() for r in caplog.records)

"""The Python package: import hygiene, objects, numpy views, errors, events, logging."""
from __future__ import annotations

import logging
import subprocess
import sys

import numpy as np
import pytest

import openflipper as of
from gl_qt_loaded import DEFINE_GL_OR_QT_LOADED


def test_import_loads_neither_gl_nor_qt():
    code = DEFINE_GL_OR_QT_LOADED + (
        "import openflipper\n"
        "print(gl_or_qt_loaded())\n"
        "sys.exit(1 if gl_or_qt_loaded() else 0)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_points_are_a_writable_view_without_copy(scene):
    m = scene.load(of.sample_path())
    p = m.points
    assert p.dtype == np.float64 and p.shape == (2930, 3) and p.flags.writeable
    assert np.shares_memory(p, m.points)
    before = m.bounding_box()
    p[:, 0] += 10.0
    m.update(of.Update.GEOMETRY)
    after = m.bounding_box()
    assert after[0][0] == pytest.approx(before[0][0] + 10.0)


def test_faces_are_cached_per_topology(scene):
    m = scene.load(of.sample_path())
    f1, f2 = m.faces, m.faces
    assert f1.shape == (5856, 3) and f1.dtype == np.int32 and not f1.flags.writeable
    assert np.shares_memory(f1, f2)  # same cache while the topology is unchanged
    assert np.array_equal(m.face_offsets, np.arange(0, 3 * 5857, 3))


def test_from_arrays_checks_shapes_and_types():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    m = of.TriangleMesh.from_arrays(V, F)
    assert m.n_vertices == 4 and m.n_faces == 4
    assert m.info()["volume"] == pytest.approx(1 / 6)
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        of.TriangleMesh.from_arrays(V[:, :2], F)
    with pytest.raises(ValueError, match=r"\(f, k\)"):
        of.TriangleMesh.from_arrays(V, F.ravel())
    with pytest.raises(TypeError, match="integer"):
        of.TriangleMesh.from_arrays(V, F.astype(float))
    with pytest.raises(TypeError, match="float"):
        of.TriangleMesh.from_arrays(V.astype(str), F)
    with pytest.raises(IndexError, match=r"\[0, 4\)"):
        of.TriangleMesh.from_arrays(V, F + 1)
    with pytest.raises(ValueError, match=r"\(f, 3\)"):
        of.TriangleMesh.from_arrays(V, np.array([[0, 1, 2, 3]]))


def test_poly_mesh_csr_and_padding():
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]], dtype=float)
    m = of.PolyMesh.from_csr(V, np.array([0, 1, 2, 3, 1, 4, 2]), np.array([0, 4, 7]))
    assert list(m.face_offsets) == [0, 4, 7]
    padded = m.faces_padded()
    assert padded.shape == (2, 4) and list(padded[1]) == [1, 4, 2, -1]
    assert not hasattr(m, "faces")


def test_removed_object_raises_instead_of_crashing(scene):
    m = scene.load(of.sample_path())
    view = m.points
    scene.remove(m)
    with pytest.raises(of.ObjectDeletedError):
        m.points
    with pytest.raises(of.ObjectDeletedError):
        m.info()
    with pytest.raises(of.ObjectDeletedError):
        scene.object(m.id if False else 1)
    assert view.shape == (2930, 3)  # the old view keeps its memory alive
    float(view.sum())


def test_several_scenes_are_independent():
    a, b = of.Scene(), of.Scene()
    ma = a.load(of.sample_path())
    assert len(a.objects) == 1 and len(b.objects) == 0
    mb = b.load(of.sample_path())
    assert ma.id == mb.id == 1 and ma is not mb


def test_groups_and_parents(scene):
    g = scene.add_group("parts")
    m = scene.load(of.sample_path())
    scene.set_parent(m, g)
    assert m.parent_id == g.id and scene.children(g.id) == [m.id]
    scene.remove(g)
    assert m.deleted and scene.objects == []


def test_events_sync_and_queued(scene):
    got = []
    scene.subscribe("ObjectUpdated", lambda e: got.append((e["id"], e["update"])))
    scene.subscribe("MyEvent", lambda e: got.append(e["payload"]))
    m = scene.load(of.sample_path())
    m.update(of.Update.SELECTION)
    assert got == [(m.id, int(of.Update.SELECTION))]
    scene.post("MyEvent", {"x": 1})
    assert len(got) == 1
    assert scene.process_events() == 1
    assert got[-1] == {"x": 1}


def test_cpp_log_reaches_python_logging(caplog):
    with caplog.at_level(logging.INFO, logger="openflipper"):
        of._core.log(30, "tests", "hello from C++")
    assert any(r.name == "openflipper.tests" and r.getMessage() == "hello from C++" for r in caplog.records)


def test_point_cloud_arrays_and_info(scene):
    P = np.random.default_rng(0).normal(size=(50, 3))
    pc = scene.add(of.PointCloud.from_arrays(P, normals=P / np.linalg.norm(P, axis=1, keepdims=True)))
    assert np.array_equal(pc.points, P) and pc.colors is None
    info = pc.info()
    assert info["vertices"] == 50 and info["attributes"] == ["normals"]
    with pytest.raises(ValueError):
        of.PointCloud.from_arrays(P[:, :2])


def test_unknown_plugin_function_is_a_clear_error(scene):
    with pytest.raises(AttributeError, match="no plug-in 'nope'"):
        scene.plugins.nope


def test_package_ships_type_information():
    from pathlib import Path

    pkg = Path(of.__file__).parent
    assert (pkg / "py.typed").exists()
    stub = (pkg / "_core.pyi").read_text()
    public = [n for n in dir(of._core) if not n.startswith("_")]
    missing = [n for n in public if n not in stub]
    assert not missing, f"_core.pyi lacks {missing}"

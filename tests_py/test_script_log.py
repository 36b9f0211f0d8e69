"""Script log: every scene-changing call is recorded and rendered as a line
of Python; replaying the log (parsed, never run) on a fresh scene
reproduces the scene bit for bit."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

REAL = ["armadillo.obj", "bunny.off", "horse.ply", "pig.stl", "spot_quadrangulated.obj", "lion_vase_poly.off"]


def assert_same_scene(a: of.Scene, b: of.Scene) -> None:
    assert a.ids() == b.ids()
    for x, y in zip(a.objects, b.objects):
        assert (x.type_name, x.name, x.visible) == (y.type_name, y.name, y.visible)
        assert np.array_equal(x.transform, y.transform)
        if hasattr(x, "points"):
            assert x.points.tobytes() == y.points.tobytes()
        if hasattr(x, "face_indices"):
            assert np.array_equal(x.face_indices, y.face_indices)
            assert np.array_equal(x.face_offsets, y.face_offsets)
        if getattr(x, "vertex_colors", None) is not None:
            assert x.vertex_colors.tobytes() == y.vertex_colors.tobytes()


@pytest.mark.parametrize("name", REAL)
def test_replay_of_load_and_edits_is_bit_exact(data_dir, name):
    s = of.Scene()
    m = s.load(data_dir / "meshes" / name)
    rng = np.random.default_rng(7)
    m.points[:] += rng.normal(scale=1e-3, size=m.points.shape)  # numpy-view edit
    m.update(of.Update.GEOMETRY)
    m.name = "edited 'mesh'"
    m.visible = False
    t = np.eye(4)
    t[:3, 3] = (1.0 / 3.0, 2.0, -0.1)
    m.transform = t
    m.set_vertex_colors(rng.random((m.n_vertices, 4), dtype=np.float32))
    s2 = of.Scene()
    s2.replay(s.script_log())
    assert_same_scene(s, s2)
    assert s2.script_log() == s.script_log()


def test_replay_of_added_removed_and_grouped_objects():
    s = of.Scene()
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.3, 0.3, 1.0 / 7.0]])
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    g = s.add_group("parts")
    tet = s.add(of.TriangleMesh.from_arrays(V, F), parent=g)
    cloud = s.add(of.PointCloud.from_arrays(V, colors=np.ones((4, 3))))
    doomed = s.load(of.sample_path())
    s.remove(doomed)
    s2 = of.Scene()
    s2.replay(s.script_log())
    assert_same_scene(s, s2)
    assert s2.object(tet.id).parent_id == g.id
    assert s2.object(cloud.id).colors.shape == (4, 4)
    with pytest.raises(of.ObjectDeletedError):
        s2.object(doomed.id)


def test_read_only_calls_are_not_logged(scene):
    m = scene.load(of.sample_path())
    n = len(scene.script_log())
    m.info()
    m.points.sum()
    _ = m.faces
    assert len(scene.script_log()) == n


def test_replay_reports_the_failing_line(scene):
    with pytest.raises(of.ScriptLogError, match="script line 1: .*not a recorded command"):
        scene.replay(["x = 1", "scene.load('/no/such/file.obj')"])
    with pytest.raises(of.FileFormatError, match="replaying line 2 .*no/such/file.obj"):
        scene.replay(["scene.clear()", "scene.load('/no/such/file.obj')"])


def test_replay_keeps_texture_coordinates():
    """Vertex and per-corner texcoords set from Python, on an added object and on a loaded one, replay exactly."""
    s = of.Scene()
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.3, 0.3, 1.0 / 7.0]])
    tet = of.TriangleMesh.from_arrays(V, np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))
    tet.set_texcoords(V[:, :2] / 3.0)  # before add: travels inside the added object
    tet = s.add(tet)
    spot = s.load(of.sample_path())  # per-corner texcoords from the file
    uv = spot.corner_texcoords * np.float32(0.5) + np.float32(1.0 / 3.0)
    spot.set_corner_texcoords(uv)  # after load: logged as its own line
    s2 = of.Scene()
    s2.replay(s.script_log())
    assert np.array_equal(s2.object(tet.id).texcoords, tet.texcoords)
    assert np.array_equal(s2.object(spot.id).corner_texcoords, uv)

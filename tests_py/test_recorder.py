"""The command recorder: one typed, numbered command per scene-changing
call, recorded after it succeeded; writes through numpy views reach the
log; replay interprets commands (from Command objects, their JSON or the
script log's lines) and never runs text; live and replayed scenes are
identical, bit for bit."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import openflipper as of
from openflipper.selection import MatrixView
from test_selection import look_at, perspective  # the camera matrices, built independently of the renderer

W, H = 320, 240


# -- helpers --------------------------------------------------------------------------
def view_of(scene, mesh):
    pts = np.asarray(mesh.points)
    c, d = (pts.min(0) + pts.max(0)) / 2, np.linalg.norm(pts.max(0) - pts.min(0))
    return MatrixView(scene, look_at(c + 1.2 * d * np.array([0.3, 0.2, 1.0]) / np.linalg.norm([0.3, 0.2, 1.0]), c),
                      perspective(50, W / H, 0.05 * d, 5 * d), W, H)


def star(cx=160, cy=120, r=90):
    a = np.linspace(0, 2 * np.pi, 10, endpoint=False)
    rad = np.where(np.arange(10) % 2 == 0, r, r * 0.45)
    return np.c_[cx + rad * np.cos(a), cy + rad * np.sin(a)]


def grid_mesh(n: int) -> of.TriangleMesh:
    """An n x n vertex grid, slightly curved, of 2 (n-1)^2 triangles."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    pts = np.c_[x.ravel(), y.ravel(), 0.1 * np.sin(3 * x.ravel()) * np.cos(2 * y.ravel())]
    i = np.arange(n * n).reshape(n, n)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel()
    faces = np.r_[np.c_[a, b, d], np.c_[a, d, c]]
    return of.TriangleMesh.from_arrays(pts, faces)


MESH_ARRAYS = ("points", "vertex_normals", "face_normals", "vertex_colors", "face_colors", "texcoords", "face_indices",
               "face_offsets")
CLOUD_ARRAYS = ("points", "normals", "colors", "radii", "selection.vertices")


def array_of(obj, name: str):
    """obj.<name> for a dotted name ('selection.vertices')."""
    for part in name.split("."):
        obj = getattr(obj, part)
    return obj


def state(scene: of.Scene) -> dict:
    """Everything an object holds, as bytes, by id."""
    out = {}
    for o in scene.objects:
        d = {"type": o.type_name, "name": o.name, "visible": o.visible, "target": o.target, "source": o.source,
             "parent": o.parent_id, "transform": o.transform.tobytes(), "base_color": o.base_color,
             "texture": None if o.texture is None else o.texture.tobytes()}
        if isinstance(o, (of.TriangleMesh, of.PolyMesh)):
            for name in MESH_ARRAYS:
                a = getattr(o, name)
                d[name] = None if a is None else np.asarray(a).tobytes()
            for part in ("vertices", "edges", "halfedges", "faces"):
                d["selection." + part] = np.asarray(getattr(o.selection, part)).tobytes()
            d["corner_texcoords"] = None if o.corner_texcoords is None else o.corner_texcoords.tobytes()
        if isinstance(o, of.PointCloud):
            for name in CLOUD_ARRAYS:
                a = array_of(o, name)
                d[name] = None if a is None else np.asarray(a).tobytes()
        out[o.id] = d
    return out


def assert_same(a: of.Scene, b: of.Scene) -> None:
    sa, sb = state(a), state(b)
    assert sa.keys() == sb.keys()
    for oid in sa:
        for key in sa[oid]:
            assert sa[oid][key] == sb[oid][key], (oid, key)


def replayed(source) -> of.Scene:
    s = of.Scene()
    s.replay(source)
    return s


# -- a whole session ------------------------------------------------------------------
@pytest.fixture(scope="module")
def session(of_data_dir):
    """Loads, edits through views (announced or not), selects with every metaphor, runs
    algorithms, undoes and redoes, sets every property; returns the scene."""
    s = of.Scene()
    m = s.load(of_data_dir / "meshes" / "bunny.off")
    view = view_of(s, m)
    rng = np.random.default_rng(3)
    m.points[:] += rng.normal(scale=1e-3, size=m.points.shape)
    m.update(of.Update.GEOMETRY)  # announced: normals recomputed, live and in the replay
    m.points[:5] *= 1.01  # not announced: recorded before the next command
    m.set_vertex_colors(rng.random((m.n_vertices, 3)))
    m.vertex_colors[::3, 0] = 0.25  # a view of the colors, not announced
    m.vertex_normals[:2] = (0, 0, 1)
    s.select(m, "volume_lasso", "vertex", view=view, polygon=star())
    s.select(m, "surface_lasso", "face", view=view, polygon=[(100, 60), (220, 60), (220, 180), (100, 180)])
    s.select(m, "sphere", "face", view=view, point=(160.25, 120.25), radius=0.02, mode="deselect")
    s.select(m, "toggle", "edge", view=view, point=(150.5, 110.5), mode="toggle")
    s.select(m, "flood_fill", "halfedge", view=view, point=(160.25, 120.25), max_angle=20)
    s.select(m, "component", "face", view=view, point=(160.25, 120.25), mode="deselect")
    s.select(m, "boundary", "vertex", view=view, point=(160.25, 120.25))
    m.selection.halfedges[::7] = True  # every selection mask has a view
    m.selection.edges[:10] = True
    s.plugins.smoother.smooth(m, iterations=3)
    s.undo(m)
    s.redo(m)
    s.backup(m, "before my edit")
    m.points[:, 1] += 0.5
    s.undo(m)  # back to the backup
    m.name = "edited 'bunny'"
    m.visible = False
    m.target, m.source = False, True
    m.base_color = (1.0, 0.2, 0.3)
    t = np.eye(4)
    t[:3, 3] = (1.0 / 3.0, 2.0, -0.1)
    m.transform = t
    m.texture = (rng.random((4, 5, 3)) * 255).astype(np.uint8)
    g = s.add_group("parts")
    cloud = s.add(of.PointCloud.from_arrays(rng.random((50, 3)), normals=rng.random((50, 3)), colors=np.ones((50, 3)),
                                            radii=np.full(50, 0.5)), parent=g)
    cloud.selection.vertices[::4] = True
    cloud.colors[:3] = (0.5, 0.25, 0.125, 1.0)
    cloud.radii[5] = 2.0
    cloud.normals[7] = (1, 0, 0)
    cloud.points[9] = (-1, -2, -3)
    part = s.plugins.selection.new_object_from_selection(m, "face")
    s.set_parent(part, g)
    tet = of.TriangleMesh.from_arrays(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.3, 0.3, 1.0 / 7.0]]),
                                      np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))
    tet.set_face_colors(np.full((4, 3), 0.5))
    tet.face_colors[1] = (0, 1, 0, 1)  # before the add: travels inside the added object
    s.add(tet)
    tet.face_colors[2] = (1, 0, 0, 1)  # after: a recorded write
    tet.set_texcoords(np.arange(8, dtype=np.float32).reshape(4, 2) / 8)
    tet.texcoords[0] = (0.9, 0.9)
    doomed = s.load(of_data_dir / "meshes" / "3holes.off")
    s.remove(doomed)
    return s


def test_session_replays_bit_for_bit_from_commands_json_and_lines(session):
    commands = session.commands()
    assert [c.seq for c in commands] == list(range(commands[0].seq, commands[0].seq + len(commands)))
    assert_same(session, replayed(commands))
    as_json = json.loads(json.dumps([c.to_json() for c in commands]))  # JSON-safe: survives a text round trip
    assert_same(session, replayed(as_json))
    lines = session.script_log()
    assert len(lines) == len(commands)
    again = replayed(lines)
    assert_same(session, again)
    assert again.script_log() == lines  # the replay records the same commands


def test_the_session_log_holds_one_command_per_call(session):
    ops = [c.op for c in session.commands()]
    # the view writes are "write" commands, of their own array
    writes = [(c.params["name"]) for c in session.commands() if c.op == "write"]
    for name in ("points", "vertex_colors", "vertex_normals", "selection.halfedges", "selection.edges", "selection.vertices",
                 "colors", "radii", "normals", "face_colors", "texcoords"):
        assert name in writes, name
    assert ops.count("undo") == 2 and ops.count("redo") == 1 and ops.count("backup") == 1
    call = next(c for c in session.commands() if c.label == "selection.new_object_from_selection")
    assert len(call.created) == 1  # the object the function added is its command's, not a separate add
    assert not any("polygon" in line or "lasso" in line for line in session.script_log())


def test_the_json_stream_replays_in_a_second_process(session, tmp_path):
    path = tmp_path / "commands.json"
    path.write_text(json.dumps([c.to_json() for c in session.commands()]))
    expected = {str(k): {key: (v.hex() if isinstance(v, bytes) else v) for key, v in d.items()} for k, d in state(session).items()}
    code = textwrap.dedent(f"""
        import json, sys
        sys.path.insert(0, {os.path.dirname(__file__)!r})
        import openflipper as of
        from test_recorder import state
        s = of.Scene()
        s.replay(open({str(path)!r}).read())
        out = {{str(k): {{key: (v.hex() if isinstance(v, bytes) else v) for key, v in d.items()}} for k, d in state(s).items()}}
        print(json.dumps(out))
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    assert got == json.loads(json.dumps(expected))


# -- writes through views -----------------------------------------------------------------
MESH_VIEWS = {
    "points": lambda m: m.points,
    "vertex_normals": lambda m: m.vertex_normals,
    "face_normals": lambda m: m.face_normals,
    "vertex_colors": lambda m: m.vertex_colors,
    "face_colors": lambda m: m.face_colors,
    "texcoords": lambda m: m.texcoords,
    "selection.vertices": lambda m: m.selection.vertices,
    "selection.edges": lambda m: m.selection.edges,
    "selection.halfedges": lambda m: m.selection.halfedges,
    "selection.faces": lambda m: m.selection.faces,
}


@pytest.mark.parametrize("name", sorted(MESH_VIEWS))
@pytest.mark.parametrize("announce", [False, True])
def test_every_writable_mesh_view_reaches_the_log(name, announce):
    s = of.Scene()
    m = s.add(grid_mesh(6))
    m.set_vertex_colors(np.full((m.n_vertices, 4), 0.5))
    m.set_face_colors(np.full((m.n_faces, 4), 0.5))
    m.set_texcoords(np.zeros((m.n_vertices, 2)))
    view = MESH_VIEWS[name](m)
    before = len(s.commands())
    if view.dtype == bool:
        view[1::3] = True
    else:
        view[2] = 0.75
    if announce:
        m.update(of.Update.SELECTION if view.dtype == bool else of.Update.COLOR)
    commands = s.commands()[before:]
    assert [c.op for c in commands] == (["write", "update"] if announce else ["write"])
    assert commands[0].params["name"] == name
    assert np.array_equal(commands[0].params["value"], view)
    assert_same(s, replayed(s.script_log()))


@pytest.mark.parametrize("name", CLOUD_ARRAYS)
def test_every_writable_point_cloud_view_reaches_the_log(name):
    s = of.Scene()
    rng = np.random.default_rng(1)
    pc = s.add(of.PointCloud.from_arrays(rng.random((20, 3)), normals=rng.random((20, 3)), colors=rng.random((20, 4)),
                                         radii=rng.random(20)))
    view = array_of(pc, name)
    if view.dtype == bool:
        view[::2] = True
    else:
        view[3] = 0.125
    s.plugins.selection.select_vertices(pc, [19])  # the next command: the write is recorded before it
    ops = [c.op for c in s.commands()]
    assert ops[-2:] == ["write", "call"] and s.commands()[-2].params["name"] == name
    assert_same(s, replayed(s.commands()))


def test_a_view_kept_across_commands_records_each_change_once():
    s = of.Scene()
    m = s.add(grid_mesh(5))
    P = m.points  # held for the whole session
    P[0, 0] = 5.0
    s.plugins.smoother.smooth(m, iterations=2)  # the write first, then the smoothing (which moves P too)
    s.plugins.smoother.smooth(m, iterations=1)  # nothing written in between: no write
    P[1, 1] = -3.0
    ops = [c.op for c in s.commands()]
    assert ops == ["add", "write", "call", "call", "write"]
    assert_same(s, replayed(s.commands()))


def test_two_lassos_with_a_cleared_view_between_replay_to_the_same_selection():
    """Defect 5: m.selection.vertices[:] = False between two lassos was not in the log."""
    s = of.Scene()
    m = s.add(grid_mesh(60))
    view = view_of(s, m)
    s.select(m, "volume_lasso", "vertex", view=view, polygon=star(150, 110, 80))
    m.selection.vertices[:] = False
    s.select(m, "volume_lasso", "vertex", view=view, polygon=star(180, 130, 40))
    live = np.flatnonzero(m.selection.vertices)
    assert 0 < len(live) < m.n_vertices
    for source in (s.commands(), s.script_log()):
        again = replayed(source)
        assert np.flatnonzero(again.object(m.id).selection.vertices).tolist() == live.tolist()


def test_update_geometry_recomputes_normals_live_and_in_the_replay():
    s = of.Scene()
    m = s.add(grid_mesh(8))
    n0 = np.array(m.vertex_normals)
    m.points[:, 2] += np.linspace(0, 1, m.n_vertices) ** 2
    m.update(of.Update.GEOMETRY)
    assert not np.array_equal(m.vertex_normals, n0)  # recomputed live
    m.points[3, 2] = 9.0
    m.vertex_normals[3] = (0, 0, 1)
    m.update(of.Update.GEOMETRY | of.Update.NORMALS)  # announced with the normals: kept as written
    assert tuple(m.vertex_normals[3]) == (0, 0, 1)
    assert_same(s, replayed(s.script_log()))


def test_set_points_copies_exactly_and_update_normals_is_recorded():
    s = of.Scene()
    m = s.add(grid_mesh(5))
    n0 = np.array(m.vertex_normals)
    m.set_points(np.asarray(m.points) * 2)
    assert np.array_equal(m.vertex_normals, n0)  # nothing derived
    m.update_normals()
    assert s.script_log()[-1] == f"scene.object({m.id}).update(of.Update.GEOMETRY)"
    assert_same(s, replayed(s.script_log()))


# -- replay never runs text -------------------------------------------------------------------
@pytest.mark.parametrize("line, reason", [
    ("import os; os.system('touch {marker}')", "several statements"),
    ("import os", "not a recorded command"),
    ("__import__('os').system('touch {marker}')", "not a recorded call"),
    ("scene.plugins.nosuch.thing(obj=scene.object(1))", "not a registered plug-in function"),
    ("scene.object(1).secret = 3", "not an object property"),
    ("scene.object(1).name = open('{marker}', 'w').name", "not a literal"),
    ("scene.object(1).points[:] = np.zeros((3, 3))", "not a literal"),
    ("scene.load(__file__)", "not a literal"),
    ("scene.plugins.smoother.smooth(obj=scene.object(1), iterations=exec('1'))", "not a literal"),
    ("scene.object(1).update(os.system)", "of.Update"),
    ("scene.plugins.meshcompare.compare(a=scene.object(1), b=scene.object(1))", "does not change the scene"),
])
def test_a_tampered_line_is_refused_naming_it_and_nothing_runs(tmp_path, of_data_dir, line, reason):
    marker = tmp_path / "pwned"
    s = of.Scene()
    lines = [f"scene.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})", line.format(marker=marker)]
    with pytest.raises(of.ScriptLogError if "registered" not in reason and "change" not in reason else ValueError,
                       match=f"line 2.*{reason}"):
        s.replay(lines)
    assert not marker.exists()
    assert s.ids() == []  # refused before anything ran, the first line included


def test_replay_keeps_the_exception_type_and_names_the_line(of_data_dir):
    s = of.Scene()
    log = [f"scene.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})",
           "scene.plugins.selection.select_vertices(obj=scene.object(1), indices=[0, 99999999])"]
    with pytest.raises(IndexError, match="replaying line 2 .*out of range"):
        s.replay(log)
    with pytest.raises(of.FileFormatError, match="replaying line 1"):
        of.Scene().replay(["scene.load('/no/such/dir/x.off')"])


def test_replay_into_a_scene_with_objects_maps_the_logs_objects(of_data_dir):
    a = of.Scene()
    m = a.load(of_data_dir / "meshes" / "bunny.off")
    a.plugins.smoother.smooth(m, iterations=2)
    m.name = "bunny"
    b = of.Scene()
    cow = b.load(of_data_dir / "meshes" / "cow.ply")
    cow_points = np.array(cow.points)
    mapping = b.replay(a.script_log())
    assert mapping == {m.id: 2}
    assert cow.name == "cow.ply" and np.array_equal(cow.points, cow_points)  # never touched
    assert b.object(2).name == "bunny" and np.array_equal(b.object(2).points, m.points)
    with pytest.raises(ValueError, match="did not create"):
        b.replay([f"scene.object({cow.id}).name = 'renamed by a log'"])
    assert cow.name == "cow.ply"


def test_plugin_names_that_are_not_identifiers_give_valid_lines():
    def stretch(scene, obj, factor):
        obj.points[:] *= factor
        return None

    of.plugins.ensure_loaded()
    of._core.register_function("my-plug in", "stretch", "scales", [
        {"name": "obj", "type": "object", "required": True}, {"name": "factor", "type": "float", "default": 2.0}],
        True, False, stretch)
    try:
        s = of.Scene()
        m = s.add(grid_mesh(4))
        s.plugins["my-plug in"].stretch(m, factor=3.0)
        line = s.script_log()[-1]
        assert line == f"scene.plugins['my-plug in'].stretch(obj=scene.object({m.id}), factor=3.0)"
        compile(line, "<log>", "exec")  # valid Python
        assert_same(s, replayed(s.script_log()))
        assert [c.op for c in s.commands()] == ["add", "call"]  # the function's own view write is part of its command
    finally:
        of._core.unregister_plugin_functions("my-plug in")


# -- a failed call records nothing --------------------------------------------------------
def test_failed_calls_change_and_record_nothing(of_data_dir):
    s = of.Scene()
    m = s.load(of_data_dir / "meshes" / "bunny.off")
    n = m.n_vertices
    before = [c.to_json_text() for c in s.commands()]
    with pytest.raises(ValueError):
        m.set_points(np.ones((n + 1, 3)))
    with pytest.raises(ValueError, match="not a Group"):
        s.add(of.TriangleMesh.from_arrays(np.eye(3), np.array([[0, 1, 2]])), parent=m)
    assert s.ids() == [m.id]  # no ghost object
    with pytest.raises(TypeError, match="bytes"):
        m.name = b"\xff"
    with pytest.raises(ValueError, match="text"):
        m.name = "caf\udcff"
    with pytest.raises(ValueError):
        m.base_color = (2.0, 0, 0)
    with pytest.raises(ValueError):
        s.plugins.smoother.smooth(m, iterations="many")
    with pytest.raises(ValueError):
        s.undo(m)  # nothing to undo
    assert [c.to_json_text() for c in s.commands()] == before
    assert repr(m) and s.script_log()  # still printable
    ok = s.add(of.TriangleMesh.from_arrays(np.eye(3), np.array([[0, 1, 2]])))
    assert ok.id == m.id + 1
    assert_same(s, replayed(s.script_log()))


def test_names_are_text_and_paths_follow_the_filesystem_encoding(tmp_path, of_data_dir):
    raw = os.path.join(os.fsencode(tmp_path), b"caf\xff.off")
    with open(os.path.join(of_data_dir, "meshes", "3holes.off"), "rb") as src, open(raw, "wb") as dst:
        dst.write(src.read())
    path = os.fsdecode(raw)  # a str with a surrogate escape, as os.listdir gives it
    s = of.Scene()
    m = s.load(path)
    assert m.source_path == path
    assert "\ufffd" in m.name and repr(m) and s.objects  # the name is text
    m.name = "Würfel ü"
    log = s.script_log()
    assert "\\udcff" in log[0]
    again = replayed(log)
    assert again.object(1).name == "Würfel ü" and again.object(1).source_path == path
    assert_same(s, again)
    assert_same(s, replayed(json.loads(json.dumps([c.to_json() for c in s.commands()]))))


# -- undo and backups -----------------------------------------------------------------------
def test_backup_is_recorded_and_undo_labels_come_from_the_commands(of_data_dir):
    s = of.Scene()
    m = s.load(of_data_dir / "meshes" / "bunny.off")
    s.backup(m, "my edit")
    m.points[:] *= 2
    assert s.undo_description(m) == "my edit"
    s.plugins.smoother.smooth(m, iterations=1)
    assert s.undo_description(m) == "smoother.smooth"
    s.undo(m)
    s.undo(m)
    assert_same(s, replayed(s.script_log()))


# -- events ----------------------------------------------------------------------------------
def test_each_command_publishes_one_event_in_order():
    s = of.Scene()
    seen = []
    s.subscribe("CommandRecorded", lambda e: seen.append((e["seq"], e["op"], e["command"].line())))
    m = s.add(grid_mesh(4))
    m.name = "grid"
    s.plugins.selection.select_vertices(m, [0, 1, 4, 5])
    s.plugins.selection.new_object_from_selection(m, "vertex")
    assert [op for _, op, _ in seen] == ["add", "set", "call", "call"]
    assert [seq for seq, _, _ in seen] == [c.seq for c in s.commands()]
    assert [line for _, _, line in seen] == s.script_log()
    assert seen[-1][2].endswith(f"# creates scene.object({m.id + 1})")


# -- selection logs are compact; the log's memory is bounded ----------------------------------
def test_a_600k_element_selection_logs_in_a_few_bytes_per_thousand_elements():
    s = of.Scene()
    m = s.add(grid_mesh(800))  # 640000 vertices
    idx = np.flatnonzero(np.linalg.norm(np.asarray(m.points)[:, :2] - 0.45, axis=1) < 0.62)
    assert len(idx) > 600_000 - 40_000
    s.plugins.selection.select_vertices(m, idx)
    line = s.script_log()[-1]
    text = s.commands()[-1].to_json_text()
    # the old log wrote every index as decimal text: about 7 bytes per element
    assert len(line) / len(idx) < 0.1 and len(text) / len(idx) < 0.1, (len(line), len(text))
    assert np.array_equal(of.Command.from_json(text).args["indices"], idx)  # exact
    m.selection.vertices[::2] = False  # a dense, irregular mask written through the view
    write = s.commands()[-1]
    assert write.op == "write" and len(write.to_json_text()) / m.n_vertices < 0.2
    assert np.array_equal(of.Command.from_json(write.to_json_text()).params["value"], m.selection.vertices)


def test_the_log_memory_is_bounded_and_spilled_commands_replay():
    s = of.Scene()
    s.set_log_memory_limit(1 << 20)
    m = s.add(grid_mesh(60))  # 3600 vertices: 86 kB of points per set_points
    rng = np.random.default_rng(5)
    for _ in range(40):
        m.set_points(np.asarray(m.points) + rng.normal(scale=1e-3, size=(m.n_vertices, 3)))
    mem = s.log_memory()
    assert mem["bytes_in_memory"] <= 1 << 20 and mem["spilled"] > 0 and os.path.exists(mem["spill_path"])
    assert mem["commands"] == 41 == len(s.commands())
    assert_same(s, replayed(s.commands()))
    spill = mem["spill_path"]
    del s, m
    import gc

    gc.collect()
    assert not os.path.exists(spill)  # removed with the scene

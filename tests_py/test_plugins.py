"""Plug-in manager: C++ and Python discovery, failures, functions, reload."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

FIXTURES = Path(__file__).parent / "fixtures" / "plugins"


def run_python(code: str, plugin_path: Path | None = None) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    if plugin_path is not None:
        env["OPENFLIPPER_PLUGIN_PATH"] = str(plugin_path)
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, env=env,
                          timeout=120)


def test_builtin_plugins_load_with_their_interfaces():
    r = run_python("""
        import json, openflipper as of
        print(json.dumps(of.plugins.list()))
    """)
    assert r.returncode == 0, r.stderr
    records = {rec["name"]: rec for rec in json.loads(r.stdout)}
    for name in ("type_mesh", "type_pointcloud", "file_obj", "file_off", "file_ply", "file_stl", "file_om", "file_xyz"):
        assert records[name]["status"] == "loaded", records.get(name)
        assert records[name]["language"] == "C++"
    assert "File" in records["file_ply"]["interfaces"]
    assert all(rec["status"] == "loaded" for rec in records.values()), [r for r in records.values() if r["status"] != "loaded"]


def test_python_plugins_failures_are_logged_and_skipped():
    r = run_python("""
        import json, openflipper as of
        s = of.Scene()
        m = s.load(of.sample_path())
        print(json.dumps({"records": of.plugins.list(),
                          "count": s.plugins.stats.vertex_count(m)}))
    """, FIXTURES)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    records = {}
    for rec in out["records"]:
        records.setdefault(rec["name"], []).append(rec)
    assert out["count"] == 2930
    assert any(rec["status"] == "loaded" and rec["language"] == "Python" for rec in records["stats"])
    assert any("already loaded" in rec["reason"] for rec in records["stats"])
    assert "No module named" in records["broken_import"][0]["reason"]
    assert "deliberate failure in init" in records["broken_init"][0]["reason"]
    assert records["gui_only"][0]["status"] == "skipped"
    # each failure was logged with its reason
    assert "broken_import" in r.stderr and "deliberate failure" in r.stderr


def test_python_function_params_are_checked_and_calls_logged():
    r = run_python("""
        import json, openflipper as of
        s = of.Scene()
        m = s.load(of.sample_path())
        x0 = float(m.points[0, 0])
        s.plugins.stats.translate(m, dx=2.5)
        try:
            s.plugins.stats.translate(m, dx=1000)
            err = ""
        except ValueError as e:
            err = str(e)
        s2 = of.Scene(); s2.replay(s.script_log())
        import numpy as np
        print(json.dumps({"moved": float(m.points[0, 0]) - x0, "err": err, "log": s.script_log()[1][:60],
                          "same": bool(np.array_equal(s2.object(1).points, m.points))}))
    """, FIXTURES)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["moved"] == 2.5
    assert "above its maximum" in out["err"]
    assert out["log"].startswith("scene.plugins.stats.translate(obj=scene.object(1), dx=2.5)"[:60])
    assert out["same"]


def test_reload_picks_up_changed_source(tmp_path):
    shutil.copy(FIXTURES / "stats_plugin.py", tmp_path / "stats_plugin.py")
    r = run_python(f"""
        import openflipper as of, pathlib
        s = of.Scene()
        m = s.load(of.sample_path())
        before = s.plugins.stats.vertex_count(m)
        p = pathlib.Path({str(tmp_path / 'stats_plugin.py')!r})
        p.write_text(p.read_text().replace("return obj.n_vertices", "return obj.n_vertices + 1000"))
        of.plugins.reload("stats")
        after = s.plugins.stats.vertex_count(m)
        print(before, after)
    """, tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["2930", "3930"]


def test_cpp_plugin_search_path_and_broken_library(tmp_path):
    (tmp_path / "of_plugin_garbage.so").write_bytes(b"not an ELF file")
    r = run_python("""
        import json, openflipper as of
        s = of.Scene(); s.load(of.sample_path())
        print(json.dumps([r for r in of.plugins.list() if r["name"] == "garbage"]))
    """, tmp_path)
    assert r.returncode == 0, r.stderr
    rec = json.loads(r.stdout)[0]
    assert rec["status"] == "failed" and "cannot open library" in rec["reason"]


def test_a_plugin_class_registers_when_defined_and_again_replaces_it():
    """As in a notebook: define the class, call it; run the cell again (a new definition), the new one answers;
    a base class without a name of its own and register=False register nothing; of.plugins.register works too."""
    r = run_python("""
        import json, openflipper as of
        s = of.Scene(); m = s.load(of.sample_path())

        class Base(of.Plugin):  # no name of its own: a base for others
            interfaces = ("Algorithm",)

        class Counter(Base):
            name = "counter"

            @of.function(changes_scene=False)
            def count(self, scene, obj: of.DataObject) -> int:
                return obj.n_vertices

        first = s.plugins.counter.count(m)

        class Counter(Base):  # the cell, edited and run again
            name = "counter"

            @of.function(changes_scene=False)
            def count(self, scene, obj: of.DataObject) -> int:
                return -obj.n_vertices

        second = s.plugins.counter.count(m)
        of.plugins.reload("counter")  # a class-defined plug-in starts again from its class
        again = s.plugins.counter.count(m)

        class Later(of.Plugin, register=False):
            name = "later"

            @of.function(changes_scene=False)
            def one(self, scene) -> int:
                return 1

        before = "later" in of.plugins
        of.plugins.register(Later)
        records = [r for r in of.plugins.list() if r["name"] in ("counter", "later", "base")]
        print(json.dumps({"first": first, "second": second, "again": again, "before": before,
                          "later": s.plugins.later.one(), "records": records}))
    """)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert (out["first"], out["second"], out["again"]) == (2930, -2930, -2930)
    assert out["before"] is False and out["later"] == 1
    names = [(rec["name"], rec["status"]) for rec in out["records"]]
    assert names.count(("counter", "loaded")) == 1 and ("later", "loaded") in names
    assert not any(n == "base" for n, _ in names)
    assert all(rec["problems"] == [] for rec in out["records"] if rec["name"] == "counter")


def test_a_changing_python_function_is_undoable_without_calling_backup():
    """A function declared as changing the scene gets a backup of the objects passed to it: undo restores the
    points bit for bit, redo re-applies; one that raises half-way leaves its object as it was, undo history too."""
    r = run_python("""
        import json, numpy as np, openflipper as of
        s = of.Scene(); m = s.load(of.sample_path())

        class Warp(of.Plugin):
            name = "warp"
            interfaces = ("Algorithm",)

            @of.function
            def twist(self, scene, obj: of.DataObject, angle: float = 0.3):
                p = obj.points
                c, sn = np.cos(angle * p[:, 1]), np.sin(angle * p[:, 1])
                p[:, 0], p[:, 2] = c * p[:, 0] - sn * p[:, 2], sn * p[:, 0] + c * p[:, 2]
                obj.update(of.Update.GEOMETRY)

            @of.function
            def half_and_fail(self, scene, obj: of.DataObject):
                obj.points[: len(obj.points) // 2] *= 3.0
                obj.update(of.Update.GEOMETRY)
                raise RuntimeError("gave up half-way")

        before = np.array(m.points, copy=True)
        s.plugins.warp.twist(m)
        twisted = np.array(m.points, copy=True)
        desc = s.undo_description(m)
        s.undo(m)
        undone = np.array_equal(m.points, before)
        s.redo(m)
        redone = np.array_equal(m.points, twisted)
        s.undo(m)
        steps = (s.undo_count(m), s.redo_count(m))
        try:
            s.plugins.warp.half_and_fail(m)
            err = ""
        except RuntimeError as e:
            err = str(e)
        print(json.dumps({"moved": not np.array_equal(twisted, before), "desc": desc, "undone": undone,
                          "redone": redone, "err": err, "after_failure": bool(np.array_equal(m.points, before)),
                          "steps": steps, "steps_after": [s.undo_count(m), s.redo_count(m)]}))
    """)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["moved"] and out["undone"] and out["redone"] and out["desc"] == "warp.twist"
    assert "gave up half-way" in out["err"] and out["after_failure"]
    assert out["steps_after"] == list(out["steps"])  # the failed call left no undo or redo step


def test_backup_names_only_object_parameters():
    r = run_python("""
        import openflipper as of
        of.Scene().load(of.sample_path())

        class Bad(of.Plugin):
            name = "bad_backup"

            @of.function(backup=("factor",))
            def f(self, scene, obj: of.DataObject, factor: float = 1.0):
                pass
        print([r["reason"] for r in of.plugins.list() if r["name"] == "bad_backup"])
    """)
    assert r.returncode != 0 or "not object parameters" in r.stdout
    assert "backup names factor, not object parameters (object parameters: obj)" in r.stdout + r.stderr


def test_plugin_functions_have_their_real_signatures_and_int_ranges():
    """inspect.signature and help() show the parameters of the specs: names, defaults, annotations, choices as
    Literal, background/progress keyword-only; Int ranges are ints in the specs, docstrings and messages."""
    import inspect
    import typing

    import openflipper as of

    s = of.Scene()
    fn = s.plugins.decimater.decimate
    sig = inspect.signature(fn)
    params = sig.parameters
    specs = of._core.functions("decimater")[0]["params"]
    assert list(params) == [p["name"] for p in specs] + ["background", "progress"]
    assert params["obj"].default is inspect.Parameter.empty and params["obj"].annotation is of.TriangleMesh
    assert params["faces"].default is None and params["faces"].annotation == (int | None)
    assert params["samples"].default == 8 and params["samples"].annotation is int
    assert typing.get_args(params["method"].annotation) == ("heap", "sweeps", "openmesh", "openmesh_multiple_choice")
    assert params["background"].kind is inspect.Parameter.KEYWORD_ONLY and params["progress"].default is None
    bound = sig.bind(object(), faces=10)  # the signature takes what the registry takes
    assert bound.arguments["faces"] == 10
    assert fn.__name__ == "decimate" and "Collapses" in fn.__doc__
    assert "samples (int, default 8; range [1, 1000])" in fn.__doc__
    assert "faces (int, default None; range [0, None])" in fn.__doc__
    by_name = {p["name"]: p for p in specs}
    assert type(by_name["faces"]["min"]) is int and type(by_name["samples"]["max"]) is int
    assert type(by_name["max_error"]["min"]) is float
    import pydoc
    assert "decimate(obj: openflipper._core.TriangleMesh, vertices: int | None = None" in pydoc.render_doc(fn, renderer=pydoc.plaintext)
    mesh = s.load(of.sample_path())
    try:
        s.plugins.decimater.decimate(mesh, samples=0, faces=10, method="openmesh_multiple_choice")
    except ValueError as exc:
        assert str(exc).endswith("is below its minimum 1")
    else:
        raise AssertionError("samples=0 was accepted")


def test_declared_interfaces_are_checked_for_python_plugins(tmp_path):
    """A Python plug-in declaring Renderer and PostProcessor that registers only functions loads, and the
    difference is reported: logged, in of.plugins.list() and by `openflipper plugins`."""
    (tmp_path / "liar.py").write_text(textwrap.dedent("""
        import openflipper as of

        class Liar(of.Plugin):
            name = "liar"
            interfaces = ("Algorithm", "Renderer", "PostProcessor")

            @of.function(changes_scene=False)
            def hello(self, scene) -> str:
                return "hi"
    """))
    r = run_python("""
        import json, openflipper as of
        print(json.dumps([r for r in of.plugins.list() if r["name"] in ("liar", "postproc_grayscale", "decimater")]))
    """, tmp_path)
    assert r.returncode == 0, r.stderr
    records = {rec["name"]: rec for rec in json.loads(r.stdout)}
    assert records["liar"]["status"] == "loaded"
    assert records["liar"]["problems"] == ["declares Renderer but registered no renderer",
                                           "declares PostProcessor but registered no post-processor"]
    assert records["postproc_grayscale"]["problems"] == [] and records["decimater"]["problems"] == []
    assert "plug-in liar declares Renderer but registered no renderer" in r.stderr
    cli = subprocess.run([sys.executable, "-m", "openflipper", "plugins"], capture_output=True, text=True,
                         env=dict(os.environ, OPENFLIPPER_PLUGIN_PATH=str(tmp_path)), timeout=120)
    assert cli.returncode == 0, cli.stderr
    assert "warning: declares PostProcessor but registered no post-processor" in cli.stdout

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

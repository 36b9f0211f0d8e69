"""Smoke suite: batch mode starts cleanly with all plug-ins, with none, and with each alone.

Each start is a fresh `openflipper run` process; it must exit 0, load what
was asked and nothing else, and log no warning or error. A deliberately
broken plug-in on OPENFLIPPER_PLUGIN_PATH is reported and skipped.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import openflipper as of

START = Path(__file__).with_name("smoke") / "start.py"
BROKEN = Path(__file__).with_name("fixtures") / "plugins"
ALL = sorted(r["name"] for r in of.plugins.list() if r["status"] == "loaded")
TYPES = {n for n in ALL if n.startswith("type_")}  # the data types always load: every other plug-in builds on them


def _start(tmp_path: Path, *options: str, env: dict | None = None) -> dict:
    out = tmp_path / "start.json"
    environment = {k: v for k, v in os.environ.items() if k not in ("OPENFLIPPER_PLUGIN_PATH", "OPENFLIPPER_DISABLE_PLUGINS")}
    environment.update(env or {})
    proc = subprocess.run([sys.executable, "-m", "openflipper", "run", *options, str(START), str(out)],
                          capture_output=True, text=True, timeout=120, env=environment)
    assert proc.returncode == 0, f"start failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    report = json.loads(out.read_text())
    report["stderr"] = proc.stderr
    return report


def _loaded(report: dict) -> set[str]:
    return {r["name"] for r in report["plugins"] if r["status"] == "loaded"}


def test_the_plugin_set_is_complete():
    # Guards the parametrization below: an empty or partial list would make the suite vacuous.
    expected = {"type_mesh", "type_pointcloud", "file_obj", "file_off", "file_ply", "file_stl", "file_om", "file_xyz",
                "render_shaded", "render_classic", "render_normals", "render_depth", "postproc_sobel", "selection",
                "decimater", "smoother", "subdivider", "primitives"}
    assert expected <= set(ALL)


def test_start_with_all_plugins(tmp_path):
    report = _start(tmp_path)
    assert report["log"] == [] and report["stderr"] == ""
    assert _loaded(report) == set(ALL)
    assert report["objects"] == 1


def test_start_with_no_plugins(tmp_path):
    report = _start(tmp_path, "--plugins", "none")
    assert report["log"] == [] and report["stderr"] == ""
    assert _loaded(report) == TYPES
    assert report["objects"] == 0


@pytest.mark.parametrize("name", sorted(set(ALL) - TYPES))
def test_start_with_one_plugin(tmp_path, name):
    report = _start(tmp_path, "--plugins", name)
    assert report["log"] == [], report["log"]
    assert report["stderr"] == ""
    assert _loaded(report) == TYPES | {name}


def test_broken_plugins_are_reported_and_skipped(tmp_path):
    report = _start(tmp_path, env={"OPENFLIPPER_PLUGIN_PATH": str(BROKEN)})
    failed = {r["name"]: r["reason"] for r in report["plugins"] if r["status"] == "failed"}
    assert "broken_import" in failed and "import failed" in failed["broken_import"]
    assert "broken_init" in failed and "exception in init" in failed["broken_init"]
    errors = [r["message"] for r in report["log"] if r["level"] == "ERROR"]
    assert any("broken_import" in m for m in errors) and any("broken_init" in m for m in errors)
    assert set(ALL) <= _loaded(report)  # everything else still came up
    assert report["objects"] == 1


def test_disable_option(tmp_path):
    report = _start(tmp_path, "--disable", "decimater,smoother")
    assert _loaded(report) == set(ALL) - {"decimater", "smoother"}
    assert report["log"] == []


# -- the desktop app, started under Xvfb (the display fixture and runner are test_app's)
from test_app import display, run_app  # noqa: E402,F401  (display is a fixture)

APP_START = """
import json, sys
import openflipper as of
json.dump({"plugins": of.plugins.list(), "errors": of.app.window.log_records(30), "objects": len(of.app.scene.objects)},
          open(sys.argv[1], "w"))
"""


def test_app_starts_with_all_plugins_and_no_warnings(display, tmp_path):
    proc, result = run_app(display, tmp_path, [of.sample_path()], APP_START)
    assert proc.returncode == 0, proc.stderr
    assert result is not None, f"the app wrote no report:\n{proc.stderr}"
    assert result["errors"] == [], result["errors"]
    loaded = {r["name"] for r in result["plugins"] if r["status"] == "loaded"}
    assert set(ALL) <= loaded
    assert result["objects"] == 1
    assert "Traceback" not in proc.stderr and "error(s) were logged" not in proc.stderr


def test_app_reports_and_skips_a_broken_plugin(display, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENFLIPPER_PLUGIN_PATH", str(BROKEN))
    proc, result = run_app(display, tmp_path, [of.sample_path()], APP_START)
    assert result is not None, f"the app wrote no report:\n{proc.stderr}"
    failed = {r["name"] for r in result["plugins"] if r["status"] == "failed"}
    assert {"broken_import", "broken_init"} <= failed
    assert "plug-in broken_import" in proc.stderr and "plug-in broken_init" in proc.stderr
    assert "error(s) were logged" in proc.stderr
    assert set(ALL) <= {r["name"] for r in result["plugins"] if r["status"] == "loaded"}
    assert result["objects"] == 1

"""The openflipper command line, through `python -m openflipper` and the console script."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import openflipper as of


def cli(*args, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "openflipper", *map(str, args)], capture_output=True, text=True,
                          timeout=120, **kw)


def test_info_json_matches_api(data_dir):
    r = cli("info", "--json", data_dir / "meshes" / "bunny.off", of.sample_path())
    assert r.returncode == 0, r.stderr
    first, second = (json.loads(line) for line in r.stdout.splitlines())
    assert first["vertices"] == 3485 and first["faces"] == 6966 and first["genus"] == 0
    assert second["vertices"] == 2930


def test_info_on_bad_file_fails_with_message(data_dir):
    r = cli("info", data_dir / "malformed" / "assimp_empty.obj")
    assert r.returncode == 1
    assert "assimp_empty.obj" in r.stderr and "error" in r.stderr


def test_convert_round_trip(tmp_path, data_dir):
    out = tmp_path / "bunny.ply"
    r = cli("convert", data_dir / "meshes" / "bunny.off", out)
    assert r.returncode == 0, r.stderr
    m = of.Scene().load(out)
    assert (m.n_vertices, m.n_faces) == (3485, 6966)


def test_convert_to_unknown_extension_fails(tmp_path):
    r = cli("convert", of.sample_path(), tmp_path / "x.unknown")
    assert r.returncode == 1 and "x.unknown" in r.stderr
    assert not (tmp_path / "x.unknown").exists()


def test_run_script_in_batch_mode(tmp_path):
    script = tmp_path / "job.py"
    script.write_text(
        "import sys\n"
        "m = scene.load(of.sample_path())\n"
        "print('faces', m.n_faces, 'args', argv[1:])\n"
        "sys.exit(3 if argv[1:] == ['fail'] else 0)\n")
    r = cli("run", script, "a", "b")
    assert r.returncode == 0, r.stderr
    assert "faces 5856 args ['a', 'b']" in r.stdout
    assert cli("run", script, "fail").returncode == 3


def test_run_reports_script_errors(tmp_path):
    script = tmp_path / "bad.py"
    script.write_text("raise RuntimeError('boom in script')\n")
    r = cli("run", script)
    assert r.returncode == 1 and "boom in script" in r.stderr
    assert cli("run", tmp_path / "missing.py").returncode == 1


def test_plugins_lists_status():
    r = cli("plugins")
    assert r.returncode == 0, r.stderr
    assert "file_ply" in r.stdout and "loaded" in r.stdout


def test_console_script_is_installed():
    exe = shutil.which("openflipper", path=str(Path(sys.executable).parent))
    assert exe, f"the openflipper console script is not installed beside {sys.executable}"
    r = subprocess.run([exe, "plugins", "--json"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and json.loads(r.stdout)


def test_usage_error_exit_code():
    assert cli("frobnicate").returncode == 2

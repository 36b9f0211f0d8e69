"""The repaired wheel (scripts/build_wheel.sh) installs into a fresh venv and works there: import, load,
render, decimate, with every shared library it needs either inside the wheel or a system runtime library
(never a file of a -dev package).

It needs the wheel: scripts/run_tests.sh builds it after the install (ccache serves the install's compiles, so
that is linking and repairing) and passes it as OPENFLIPPER_WHEEL=path/to/openflipper-...manylinux...whl; in a
plain pytest run set OPENFLIPPER_TEST_WHEEL=1 to build it here (a full Release build when the cache is cold).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import venv
from pathlib import Path

import pytest

from gl_qt_loaded import DEFINE_GL_OR_QT_LOADED

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(not (os.environ.get("OPENFLIPPER_TEST_WHEEL") or os.environ.get("OPENFLIPPER_WHEEL")),
                                reason="needs the wheel: OPENFLIPPER_WHEEL=<wheel> (scripts/run_tests.sh sets it) or OPENFLIPPER_TEST_WHEEL=1")

SMOKE = DEFINE_GL_OR_QT_LOADED + """
import json
import numpy as np
import openflipper as of
gl_before = gl_or_qt_loaded(libraries=False)
scene = of.Scene()
mesh = scene.load(of.sample_path())
img = scene.snapshot(160, 120, draw_mode="flat")
scene.plugins.decimater.decimate(mesh, faces=1000)
print(json.dumps({"file": of.__file__, "faces": mesh.n_faces, "drawn": float((img[..., :3] < 250).any(axis=2).mean()),
                  "shape": list(img.shape), "plugins": len(of.plugins.names()), "gl_before": gl_before}))
"""


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    given = os.environ.get("OPENFLIPPER_WHEEL")
    if given:
        return Path(given).resolve()
    out = tmp_path_factory.mktemp("dist")
    r = subprocess.run(["bash", str(ROOT / "scripts" / "build_wheel.sh"), str(out)], capture_output=True, text=True,
                       timeout=7200, env=dict(os.environ, PYTHON=sys.executable))
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-5000:]
    return Path(r.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory) -> Path:
    """A fresh venv (no system site-packages) with the wheel and its Python dependencies from the index."""
    root = tmp_path_factory.mktemp("venv")
    venv.EnvBuilder(with_pip=True).create(root)
    python = root / "bin" / "python"
    r = subprocess.run([str(python), "-m", "pip", "install", "-q", str(wheel)], capture_output=True, text=True, timeout=1200,
                       env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
    assert r.returncode == 0, r.stdout + r.stderr
    return python


def test_wheel_has_a_manylinux_tag(wheel):
    assert "manylinux" in wheel.name and wheel.name.endswith("_x86_64.whl"), wheel.name


def test_wheel_installs_and_runs_in_a_fresh_venv(installed, tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "OPENFLIPPER_PLUGIN_PATH")}
    r = subprocess.run([str(installed), "-c", SMOKE], capture_output=True, text=True, timeout=300, cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout.strip().splitlines()[-1])
    assert got["file"].startswith(str(installed.parent.parent))      # the venv's copy, not the source tree
    assert 996 <= got["faces"] <= 1000 and got["shape"] == [120, 160, 4] and got["drawn"] > 0.05
    assert got["plugins"] > 30 and got["gl_before"] == []


def _dpkg_owner(path: str) -> str | None:
    r = subprocess.run(["dpkg", "-S", path], capture_output=True, text=True)
    if r.returncode != 0:
        real = os.path.realpath(path)
        r = subprocess.run(["dpkg", "-S", real], capture_output=True, text=True)
    return r.stdout.split(":")[0] if r.returncode == 0 else None


def test_no_library_of_the_installed_wheel_resolves_to_a_dev_package(installed):
    site = Path(subprocess.check_output([str(installed), "-c", "import openflipper, os; print(os.path.dirname(os.path.dirname(openflipper.__file__)))"],
                                        text=True, env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"}).strip())
    objects = [p for p in site.rglob("*.so*") if "openflipper" in str(p.relative_to(site)).split(os.sep)[0]]
    assert any(p.name.startswith("_core") for p in objects) and any("of_plugin_" in p.name for p in objects)
    bundled = {p.name for p in (site / "openflipper.libs").iterdir()} if (site / "openflipper.libs").exists() else set()
    assert any("OpenMesh" in n for n in bundled) and any("epoxy" in n for n in bundled), sorted(bundled)
    outside: dict[str, str] = {}
    for obj in objects:
        out = subprocess.run(["ldd", str(obj)], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if "not found" in line:
                pytest.fail(f"{obj.name}: {line.strip()}")
            if "=>" in line and "/" in line.split("=>")[1]:
                path = line.split("=>")[1].split("(")[0].strip()
                if not path.startswith(str(site)):
                    outside[path] = obj.name
    owners = {path: _dpkg_owner(path) for path in outside}
    dev = {p: o for p, o in owners.items() if o and o.endswith("-dev")}
    assert not dev, f"resolved to -dev packages: {dev}"
    system = {Path(p).name.split(".so")[0] for p in outside}
    assert not system & {"libOpenMeshCore", "libembree3", "libtbb", "libepoxy", "libpng16", "libmeshoptimizer"}, sorted(system)

"""Types: the shipped _core.pyi is what pybind11-stubgen makes of the module in use, the package is marked
typed (py.typed), and a user's script passes mypy --strict against it while a wrong one fails."""
from __future__ import annotations

import ast
import os
import subprocess
import sys
import venv
from pathlib import Path

import pytest

import openflipper as of

HERE = Path(__file__).resolve().parent / "typing"


def test_package_is_typed_and_ships_core_stubs():
    assert (Path(of.__file__).parent / "py.typed").exists()
    stub = Path(of.__file__).parent / "_core.pyi"
    assert stub.exists()
    tree = ast.parse(stub.read_text())
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(of._core) if not n.startswith("__")}
    assert not public - stubbed - {"annotations"}, f"not in the stub: {sorted(public - stubbed)}"


def test_core_stubs_match_the_module(tmp_path):
    """The build generates _core.pyi; regenerated from the module imported now, it is the same file."""
    r = subprocess.run([sys.executable, "-m", "pybind11_stubgen", "_core", "-o", str(tmp_path), "--ignore-all-errors"],
                       capture_output=True, text=True, timeout=300, env=dict(os.environ, PYTHONPATH=str(Path(of._core.__file__).parent)))
    assert r.returncode == 0, r.stderr
    fresh = (tmp_path / "_core.pyi").read_text()
    shipped = (Path(of.__file__).parent / "_core.pyi").read_text()
    assert fresh == shipped, "the shipped _core.pyi is stale: rebuild (cmake --build) to regenerate it"


@pytest.fixture(scope="module")
def typed_env(tmp_path_factory) -> Path:
    """A bare venv that sees openflipper and numpy as installed packages (.pth files), as a user's would:
    mypy checks the user's code strictly and takes the package's own types as given."""
    root = tmp_path_factory.mktemp("typed-venv")
    venv.EnvBuilder(with_pip=False).create(root)
    python = root / "bin" / "python"
    target = Path(subprocess.check_output([str(python), "-c", "import site; print(site.getsitepackages()[0])"], text=True).strip())
    import numpy

    (target / "deps.pth").write_text(f"{Path(of.__file__).resolve().parent.parent}\n{Path(numpy.__file__).parent.parent}\n")
    return python


def mypy(python: Path, *files: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(HERE / "mypy.ini"), "--python-executable",
                           str(python), *map(str, files)], capture_output=True, text=True, timeout=600, cwd=HERE)


def test_a_users_script_passes_mypy_strict(typed_env):
    r = mypy(typed_env, HERE / "user_script.py")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Success: no issues found in 1 source file" in r.stdout


def test_mypy_strict_catches_misuse_through_the_stubs(typed_env, tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import openflipper as of\n"
                   "scene = of.Scene()\n"
                   "view = scene.view(10, 10)\n"
                   "view.camera.orbit('left')\n"                      # a str for degrees
                   "n: str = of.TriangleMesh().n_vertices\n"           # an int from the C++ stub
                   "scene.load(3.5)\n")
    r = mypy(typed_env, bad)
    assert r.returncode == 1
    assert 'Argument 1 to "orbit" of "Camera" has incompatible type "str"; expected "float"' in r.stdout
    assert 'Incompatible types in assignment (expression has type "int", variable has type "str")' in r.stdout
    assert 'Argument 1 to "load" of "Scene" has incompatible type "float"' in r.stdout


def test_the_typed_user_script_runs(tmp_path):
    r = subprocess.run([sys.executable, str(HERE / "user_script.py")], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr

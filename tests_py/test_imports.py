"""The package's import structure: every submodule imports on its own, the import graph between submodules
has no cycle (module-level and function-level imports alike), and no attribute of the package hides a
submodule of the same name (``of.plugins`` is the plug-in manager; its module is ``plugin_manager``)."""
from __future__ import annotations

import ast
import importlib
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

import openflipper as of

PACKAGE = Path(of.__file__).parent
# __main__ runs the command line when imported; _core and _app are extension modules.
MODULES = sorted(m.name for m in pkgutil.walk_packages([str(PACKAGE)], "openflipper.")
                 if m.name.rsplit(".", 1)[-1] not in ("__main__", "_core", "_app"))


def _source(module: str) -> Path:
    rel = Path(*module.split(".")[1:])
    path = PACKAGE / rel.with_suffix(".py")
    return path if path.exists() else PACKAGE / rel / "__init__.py"


def _imports(module: str) -> set[str]:
    """The openflipper submodules `module` imports anywhere in its source (the package root excluded)."""
    tree = ast.parse(_source(module).read_text(), str(_source(module)))
    package = module if _source(module).name == "__init__.py" else module.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(package.split(".")[: len(package.split(".")) - node.level + 1] + ([base] if base else []))
            if not base.startswith("openflipper"):
                continue
            for alias in node.names:  # `from . import x` may name a submodule
                candidate = f"{base}.{alias.name}"
                out.add(candidate if candidate in MODULES else base)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.startswith("openflipper."))
    return {m for m in out if m in MODULES and m != module}


def test_the_graph_sees_imports_inside_functions():
    assert "openflipper.plugin_manager" in _imports("openflipper.selection")
    assert "openflipper.gpu_pick" in _imports("openflipper.view_selection")  # imported inside a method


def test_the_import_graph_between_submodules_is_acyclic():
    graph = {m: _imports(m) for m in MODULES}
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                cycle = path[path.index(n):] + [n]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if n not in state:
                visit(n, path + [n])
        state[m] = 2

    for m in MODULES:
        if m not in state:
            visit(m, [m])


@pytest.mark.parametrize("module", MODULES)
def test_each_submodule_imports_alone_in_a_fresh_interpreter(module):
    r = subprocess.run([sys.executable, "-c", f"import {module}"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_no_package_attribute_hides_a_submodule():
    assert isinstance(of.plugins, of.plugin_manager.PluginManager)
    assert "openflipper.plugins" not in MODULES
    for m in MODULES:
        importlib.import_module(m)
    hidden = [m for m in MODULES if getattr(sys.modules[m.rsplit(".", 1)[0]], m.rsplit(".", 1)[1]) is not sys.modules[m]]
    assert hidden == [], f"package attributes that are not the submodule of their name: {hidden}"

"""Plug-in discovery and management: C++ libraries and Python plug-ins.

C++ plug-ins come from the package's ``plugins/`` folder and from every
folder in ``OPENFLIPPER_PLUGIN_PATH``. Python plug-ins come from the shipped
``plugins_py/`` folder, from ``OPENFLIPPER_PLUGIN_PATH`` and from the
entry-point group ``openflipper.plugins``. A plug-in that fails to load is
logged with the reason and skipped; the others keep working.
"""
from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import inspect
import logging
import os
import sys
import threading
from pathlib import Path
from types import ModuleType

from . import _core
from .plugin import Plugin, register_plugin_functions

_log = logging.getLogger("openflipper.plugins")
_PACKAGE_DIR = Path(os.path.abspath(__file__)).parent  # not resolve(): dev builds symlink the sources


def _search_dirs() -> list[Path]:
    extra = [Path(p) for p in os.environ.get("OPENFLIPPER_PLUGIN_PATH", "").split(os.pathsep) if p]
    return extra


class _LoadedPython:
    def __init__(self, plugin: Plugin, module: ModuleType, source: str):
        self.plugin = plugin
        self.module = module
        self.source = source


class PluginManager:
    """``of.plugins``: lists, loads and reloads plug-ins.

    ``of.plugins.ensure_loaded()`` runs once on first use (first load, first
    function call); importing openflipper loads nothing.
    """

    def __init__(self) -> None:
        self._lock = threading.RLock()
        self._loaded = False
        self._python: dict[str, _LoadedPython] = {}
        self.batch_mode = True
        self.disabled: set[str] = set(filter(None, os.environ.get("OPENFLIPPER_DISABLE_PLUGINS", "").split(",")))
        self.only: set[str] | None = None

    # -- loading --------------------------------------------------------
    def ensure_loaded(self) -> None:
        with self._lock:
            if self._loaded:
                return
            self._loaded = True
            self._load_cpp(_PACKAGE_DIR / "plugins")
            for d in _search_dirs():
                self._load_cpp(d)
            self._load_python_dir(_PACKAGE_DIR / "plugins_py")
            for d in _search_dirs():
                self._load_python_dir(d)
            self._load_entry_points()

    def configure(self, only: set[str] | None = None, disabled: set[str] | None = None, batch_mode: bool = True) -> None:
        """Chooses which plug-ins load (before the first use): ``only`` a set of names, or none with ``set()``."""
        with self._lock:
            if self._loaded:
                raise RuntimeError("plug-ins are already loaded; configure() must come before first use")
            self.only = only
            self.disabled = set(disabled or ()) | self.disabled
            self.batch_mode = batch_mode

    def _wanted(self, name: str) -> bool:
        if name in self.disabled:
            return False
        return self.only is None or name in self.only

    def _load_cpp(self, directory: Path) -> None:
        if not directory.is_dir():
            return
        for lib in sorted(directory.glob("of_plugin_*.so")):
            name = lib.stem[len("of_plugin_"):]
            # Types are the foundation every other plug-in builds on.
            if self._wanted(name) or name.startswith("type_"):
                _core.load_plugin_library(str(lib), self.batch_mode)

    def _load_python_dir(self, directory: Path) -> None:
        if not directory.is_dir():
            return
        for path in sorted(directory.iterdir()):
            if path.name.startswith(("_", ".")):
                continue
            if path.suffix == ".py" or (path.is_dir() and (path / "__init__.py").exists()):
                self._load_python_source(path)

    def _load_entry_points(self) -> None:
        try:
            eps = importlib.metadata.entry_points(group="openflipper.plugins")
        except Exception as exc:  # a broken distribution must not stop the rest
            _log.error("cannot read entry points: %s", exc)
            return
        for ep in eps:
            try:
                obj = ep.load()
            except Exception as exc:
                self._fail(ep.name, f"entry point {ep.value}", f"import failed: {type(exc).__name__}: {exc}")
                continue
            module = obj if isinstance(obj, ModuleType) else sys.modules.get(getattr(obj, "__module__", ""), None)
            classes = [obj] if inspect.isclass(obj) else _plugin_classes(obj)
            for cls in classes:
                self._start(cls, module, f"entry point {ep.value}")

    def _module_name(self, path: Path) -> str:
        return "openflipper_plugins." + path.stem

    def _load_python_source(self, path: Path) -> None:
        mod_name = self._module_name(path)
        try:
            target = path / "__init__.py" if path.is_dir() else path
            spec = importlib.util.spec_from_file_location(mod_name, target,
                                                          submodule_search_locations=[str(path)] if path.is_dir() else None)
            module = importlib.util.module_from_spec(spec)
            sys.modules[mod_name] = module
            spec.loader.exec_module(module)
        except Exception as exc:
            sys.modules.pop(mod_name, None)
            self._fail(path.stem, str(path), f"import failed: {type(exc).__name__}: {exc}")
            return
        for cls in _plugin_classes(module):
            self._start(cls, module, str(path))

    def _start(self, cls: type, module: ModuleType | None, source: str) -> None:
        name = getattr(cls, "name", "") or cls.__name__.lower()
        if not self._wanted(name):
            return
        with self._lock:
            if name in self._python or _core.plugin_loaded(name):
                self._fail(name, source, f"a plug-in named '{name}' is already loaded")
                return
            if self.batch_mode and not getattr(cls, "batch_ok", True):
                _core.record_plugin({"name": name, "path": source, "status": "skipped", "reason": "needs a GUI (batch mode)",
                                     "interfaces": list(cls.interfaces), "batch_ok": False})
                return
            try:
                plugin = cls()
                plugin.name = name
                register_plugin_functions(plugin)
                plugin.init()
            except Exception as exc:
                _core.unregister_plugin_functions(name)
                self._fail(name, source, f"exception in init: {type(exc).__name__}: {exc}")
                return
            self._python[name] = _LoadedPython(plugin, module, source)
            _core.record_plugin({"name": name, "description": plugin.description, "version": plugin.version,
                                 "interfaces": list(plugin.interfaces), "batch_ok": plugin.batch_ok, "path": source,
                                 "status": "loaded"})

    def _fail(self, name: str, source: str, reason: str) -> None:
        _core.record_plugin({"name": name, "path": source, "status": "failed", "reason": reason})
        _core.log(40, "plugins", f"plug-in {name} ({source}) not loaded: {reason}")

    # -- run-time extension ---------------------------------------------
    def load(self, path: str | os.PathLike) -> None:
        """Loads one more plug-in: a .so (C++) or a .py file / package (Python)."""
        self.ensure_loaded()
        p = Path(path)
        if p.suffix == ".so":
            if not _core.load_plugin_library(str(p), self.batch_mode):
                raise _core.PluginError(self._reason(p.stem[len("of_plugin_"):]) or f"cannot load {p}")
        else:
            self._load_python_source(p)

    def reload(self, name: str) -> None:
        """Re-imports a Python plug-in from its (changed) source and re-registers it, without restarting."""
        self.ensure_loaded()
        with self._lock:
            entry = self._python.get(name)
            if entry is None:
                raise _core.PluginError(f"no Python plug-in named '{name}' is loaded")
            try:
                entry.plugin.shutdown()
            except Exception as exc:
                _log.warning("shutdown of %s failed: %s", name, exc)
            _core.unregister_plugin_functions(name)
            _core.forget_plugin(name)
            del self._python[name]
            source = Path(entry.source)
            if source.exists():
                sys.modules.pop(self._module_name(source), None)
                self._load_python_source(source)
            elif entry.module is not None:
                module = importlib.reload(entry.module)
                for cls in _plugin_classes(module):
                    self._start(cls, module, entry.source)
            if name not in self._python:
                raise _core.PluginError(f"reloading '{name}' failed: {self._reason(name)}")

    def _reason(self, name: str) -> str:
        for rec in reversed(_core.plugin_records()):
            if rec["name"] == name and rec["status"] != "loaded":
                return rec["reason"]
        return ""

    # -- queries ----------------------------------------------------------
    def list(self) -> list[dict]:
        """Every plug-in seen: name, language, interfaces, batch_ok, status, reason, path."""
        self.ensure_loaded()
        return _core.plugin_records()

    def names(self) -> list[str]:
        return sorted({r["name"] for r in self.list() if r["status"] == "loaded"})

    def python_plugin(self, name: str) -> Plugin:
        self.ensure_loaded()
        return self._python[name].plugin

    def functions(self, plugin: str = "") -> list[dict]:
        self.ensure_loaded()
        return _core.functions(plugin)

    def __contains__(self, name: str) -> bool:
        return name in self.names()

    def __repr__(self) -> str:
        return f"<openflipper plug-ins: {', '.join(self.names())}>"


def _plugin_classes(module: ModuleType) -> list[type]:
    return [obj for obj in vars(module).values()
            if inspect.isclass(obj) and issubclass(obj, Plugin) and obj is not Plugin
            and obj.__module__ == module.__name__]


plugins = PluginManager()

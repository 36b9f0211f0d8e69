"""Plug-in discovery and management: C++ libraries and Python plug-ins.

C++ plug-ins come from the package's ``plugins/`` folder and from every
folder in ``OPENFLIPPER_PLUGIN_PATH``. Python plug-ins come from the shipped
``plugins_py/`` folder, from ``OPENFLIPPER_PLUGIN_PATH`` and from the
entry-point group ``openflipper.plugins``; a Plugin class defined anywhere
else (a script, a notebook) registers itself when it is defined
(``openflipper.plugin``), or through ``of.plugins.register(cls)``. A
plug-in that fails to load is logged with the reason and skipped; the
others keep working. One whose declared interfaces and registrations
disagree (declares Renderer, registers no renderer) loads and is reported:
logged, and listed under ``problems`` by ``of.plugins.list()`` and
``openflipper plugins``.
"""
from __future__ import annotations

import contextlib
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
from . import plugin as _plugin_module
from .plugin import Plugin, register_plugin_functions

_log = logging.getLogger("openflipper.plugins")
_PACKAGE_DIR = Path(os.path.abspath(__file__)).parent  # not resolve(): dev builds symlink the sources


def _search_dirs() -> list[Path]:
    extra = [Path(p) for p in os.environ.get("OPENFLIPPER_PLUGIN_PATH", "").split(os.pathsep) if p]
    return extra


_DEFINED = "class "  # source of a plug-in registered on its class definition: "class module.Name"


class _LoadedPython:
    def __init__(self, plugin: Plugin, cls: type, module: ModuleType | None, source: str):
        self.plugin = plugin
        self.cls = cls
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
        self._importing = threading.local()  # depth > 0 while this thread imports plug-in files: they are registered by the loader
        self._listeners: list = []  # fn(event, name, plugin): "started" after init, "stopped" before shutdown

    # -- lifecycle listeners (the desktop app builds and removes plug-in UI on these) --
    def add_listener(self, fn) -> None:
        """fn(event, name, plugin) on each Python plug-in's "started" (after init) and "stopped" (before shutdown)."""
        self._listeners.append(fn)

    def remove_listener(self, fn) -> None:
        if fn in self._listeners:
            self._listeners.remove(fn)

    def _notify(self, event: str, name: str, plugin: Plugin) -> None:
        for fn in list(self._listeners):
            try:
                fn(event, name, plugin)
            except Exception as exc:  # a listener's failure must not stop the plug-in
                _log.error("plug-in %s %s: listener failed: %s: %s", name, event, type(exc).__name__, exc)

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
                with self._importing_files():
                    obj = ep.load()
            except (Exception, SystemExit) as exc:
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
            with self._importing_files():
                spec.loader.exec_module(module)
        except (Exception, SystemExit) as exc:  # sys.exit() at import skips the file, not the process
            sys.modules.pop(mod_name, None)
            self._fail(path.stem, str(path), f"import failed: {type(exc).__name__}: {exc}")
            return
        for cls in _plugin_classes(module):
            self._start(cls, module, str(path))

    @contextlib.contextmanager
    def _importing_files(self):
        self._importing.depth = getattr(self._importing, "depth", 0) + 1
        try:
            yield
        finally:
            self._importing.depth -= 1

    def _class_defined(self, cls: type) -> None:
        """Plugin.__init_subclass__'s hook: registers a class defined outside the plug-in files."""
        if getattr(self._importing, "depth", 0):
            return  # the file's loader registers it, with the file as its source
        with self._lock:
            self.register(cls)

    def register(self, cls: type) -> None:
        """Registers a Plugin class defined in a script or notebook (defining one with a name does it already).

        A class registered so before under the same name (a notebook cell run again) is replaced.
        """
        if not (inspect.isclass(cls) and issubclass(cls, Plugin)):
            raise TypeError(f"of.plugins.register needs a subclass of of.Plugin, got {cls!r}")
        problem = _class_problem(cls)
        if problem:
            raise TypeError(f"plug-in class {cls.__qualname__}: {problem}")
        self.ensure_loaded()
        name = _plugin_name(cls)
        with self._lock:
            old = self._python.get(name)
            if old is not None and old.source.startswith(_DEFINED):
                self._stop(name)
            self._start(cls, sys.modules.get(cls.__module__), f"{_DEFINED}{cls.__module__}.{cls.__qualname__}")
        if name not in self._python and self._wanted(name):
            raise _core.PluginError(f"plug-in '{name}' not registered: {self._reason(name)}")

    def _start(self, cls: type, module: ModuleType | None, source: str) -> None:
        problem = _class_problem(cls)
        if problem:
            self._fail(cls.__name__.lower(), source, f"class {cls.__qualname__}: {problem}")
            return
        name = _plugin_name(cls)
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
            plugin = None

            def start() -> None:
                nonlocal plugin
                plugin = cls()
                plugin.name = name
                register_plugin_functions(plugin)
                plugin.init()

            try:
                registered = _core._record_registrations(start)
            except Exception as exc:
                _core.unregister_plugin_functions(name)
                self._fail(name, source, f"exception in init: {type(exc).__name__}: {exc}")
                return
            self._python[name] = _LoadedPython(plugin, cls, module, source)
            _core.record_plugin({"name": name, "description": plugin.description, "version": plugin.version,
                                 "interfaces": list(plugin.interfaces), "batch_ok": plugin.batch_ok, "path": source,
                                 "status": "loaded",
                                 "problems": _core.interface_problems(list(plugin.interfaces), registered)})
        self._notify("started", name, plugin)

    def _stop(self, name: str) -> _LoadedPython:
        """Shuts a Python plug-in down and unregisters it; returns what it was."""
        entry = self._python.pop(name)
        self._notify("stopped", name, entry.plugin)
        try:
            entry.plugin.shutdown()
        except Exception as exc:
            _log.warning("shutdown of %s failed: %s", name, exc)
        _core.unregister_plugin_functions(name)
        _core.forget_plugin(name)
        return entry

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
        """Re-imports a Python plug-in from its (changed) source and re-registers it, without restarting.

        A plug-in registered on its class definition is started again from that class.
        """
        self.ensure_loaded()
        with self._lock:
            if name not in self._python:
                raise _core.PluginError(f"no Python plug-in named '{name}' is loaded")
            entry = self._stop(name)
            source = Path(entry.source)
            if entry.source.startswith(_DEFINED):
                self._start(entry.cls, entry.module, entry.source)
            elif source.exists():
                sys.modules.pop(self._module_name(source), None)
                self._load_python_source(source)
            elif entry.module is not None:
                with self._importing_files():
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


def _plugin_name(cls: type) -> str:
    return getattr(cls, "name", "") or cls.__name__.lower()


def _class_problem(cls: type) -> str | None:
    """Why a Plugin class cannot be loaded (its attributes have the wrong types), or None."""
    for attr, kind in (("name", str), ("description", str), ("version", str), ("batch_ok", bool)):
        value = getattr(cls, attr, None)
        if not isinstance(value, kind):
            what = "a method (a function of that name shadows it: rename the function)" if callable(value) \
                else f"{type(value).__name__} {value!r}"
            return f"the class attribute '{attr}' must be a {kind.__name__}, got {what}"
    interfaces = getattr(cls, "interfaces", ())
    if not isinstance(interfaces, (list, tuple)) or not all(isinstance(i, str) for i in interfaces):
        return f"the class attribute 'interfaces' must be a sequence of str, got {interfaces!r}"
    return None


def _plugin_classes(module: ModuleType) -> list[type]:
    return [obj for obj in vars(module).values()
            if inspect.isclass(obj) and issubclass(obj, Plugin) and obj is not Plugin
            and obj.__module__ == module.__name__]


plugins = PluginManager()
_plugin_module._class_defined.append(plugins._class_defined)

"""Base class and decorators for Python plug-ins::

    class Stats(of.Plugin):
        name = "stats"
        description = "mesh statistics"
        interfaces = ("Algorithm",)

        @of.function(changes_scene=False)
        def vertex_count(self, scene, obj: of.DataObject) -> int:
            "Number of vertices."
            return obj.n_vertices

    scene.plugins.stats.vertex_count(mesh)

A class that sets its own ``name`` is registered when it is defined (in a
script, a notebook cell, a module); defining it again (a cell run again)
replaces the old one. Classes in plug-in files (``plugins_py/``,
``OPENFLIPPER_PLUGIN_PATH``, entry points) are registered by the plug-in
manager when it loads the file. ``class Base(of.Plugin, register=False)``
opts out; ``of.plugins.register(cls)`` registers one explicitly.

Functions are registered in the C++ function registry, so Python, the CLI,
the app's toolboxes and the script log see them like C++ ones. Parameter
types come from annotations; ranges and choices from ``of.Param`` defaults.
A function that changes the scene (the default) backs up the objects passed
to it before it runs (``backup=``), so ``scene.undo(obj)`` restores them,
and restores them if it raises.
"""
from __future__ import annotations

import inspect
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

from . import _core


@dataclass
class Param:
    """Default value plus constraints for a plug-in function parameter."""

    default: Any = None
    min: float | int | None = None
    max: float | int | None = None
    choices: Sequence[str] = field(default_factory=tuple)
    doc: str = ""
    object_type: str = ""


class Plugin:
    """Derive from this to write a Python plug-in.

    Class attributes: ``name`` (unique), ``description``, ``interfaces``
    (e.g. ("Algorithm",)), ``batch_ok`` (works without a GUI). Lifecycle:
    the plug-in manager instantiates the class, registers its ``@function``
    methods, calls ``init()``; ``shutdown()`` runs before unload or reload. In the
    desktop app ``init_ui(window)`` adds the plug-in's panels and actions.
    """

    name: str = ""
    description: str = ""
    version: str = "1.0"
    interfaces: Sequence[str] = ()
    batch_ok: bool = True

    def __init_subclass__(cls, register: bool | None = None, **kwargs) -> None:
        super().__init_subclass__(**kwargs)
        # Base classes (no name of their own) wait to be derived from.
        if register or (register is None and "name" in cls.__dict__):
            for hook in _class_defined:
                hook(cls)

    def init(self) -> None:
        """Called once after the plug-in's functions are registered."""

    def shutdown(self) -> None:
        """Called before the plug-in is unloaded or reloaded."""

    def init_ui(self, window) -> None:
        """In the desktop app: called with ``of.app.window`` once the window is up (or the plug-in loads, if
        later). Panels, menu and toolbar actions made here belong to the plug-in: they are removed when it is
        reloaded or unloaded, and made again by the new instance's init_ui."""


# Called with each Plugin subclass that registers on definition (the plug-in
# manager installs its hook here: this module does not import it).
_class_defined: list[Callable[[type], None]] = []


def function(fn: Callable | None = None, *, changes_scene: bool = True, long_running: bool = False, name: str = "",
             backup: bool | Sequence[str] = True):
    """Marks a Plugin method as a registered function.

    changes_scene: the call is logged and undoable. backup (only with
    changes_scene): which object parameters are backed up before the call,
    so ``scene.undo(obj)`` restores them bit for bit: True every object
    passed, a list of parameter names those, False none (the function calls
    ``scene.backup(obj)`` itself).
    """

    def mark(f: Callable) -> Callable:
        f._of_function = {"changes_scene": changes_scene, "long_running": long_running, "name": name or f.__name__,
                          "backup": backup if changes_scene else False}
        return f

    return mark(fn) if fn is not None else mark


_TYPE_NAMES = {bool: "bool", int: "int", float: "float", str: "str", "bool": "bool", "int": "int", "float": "float", "str": "str"}


def _param_type(annotation: Any, default: Any) -> str:
    if annotation is not inspect.Parameter.empty:
        if annotation in _TYPE_NAMES:
            return _TYPE_NAMES[annotation]
        text = annotation if isinstance(annotation, str) else getattr(annotation, "__name__", str(annotation))
        if text in _TYPE_NAMES:
            return _TYPE_NAMES[text]
        if "list[int]" in str(text):
            return "list[int]"
        if "list[float]" in str(text):
            return "list[float]"
        return "object"
    if isinstance(default, bool):
        return "bool"
    for py_type in (int, float, str):
        if isinstance(default, py_type):
            return _TYPE_NAMES[py_type]
    return "object"


def function_specs(plugin: Plugin) -> list[tuple[dict, Callable]]:
    """(spec dict, bound method) for each @function method of a plug-in instance."""
    out = []
    for attr in dir(type(plugin)):
        method = getattr(plugin, attr, None)
        meta = getattr(method, "_of_function", None)
        if meta is None:
            continue
        sig = inspect.signature(method)
        names = list(sig.parameters)
        if not names or names[0] != "scene":
            raise TypeError(f"{plugin.name}.{attr}: the first parameter after self must be 'scene'")
        params = []
        for pname in names[1:]:
            p = sig.parameters[pname]
            d = p.default
            constraints = d if isinstance(d, Param) else Param(default=None if d is inspect.Parameter.empty else d)
            spec = {
                "name": pname,
                "type": _param_type(p.annotation, constraints.default),
                "doc": constraints.doc,
                "default": constraints.default,
                "required": d is inspect.Parameter.empty,
                "min": constraints.min,
                "max": constraints.max,
                "choices": list(constraints.choices),
                "object_type": constraints.object_type,
            }
            params.append(spec)
        doc = inspect.getdoc(method) or ""
        backed_up = _backed_up(plugin, attr, meta["backup"], params)
        out.append(({"name": meta["name"], "doc": doc, "params": params, "changes_scene": meta["changes_scene"],
                     "long_running": meta["long_running"], "backup": backed_up}, method))
    return out


def _backed_up(plugin: Plugin, attr: str, backup: bool | Sequence[str], params: list[dict]) -> list[str]:
    """The object parameters a call backs up."""
    objects = [p["name"] for p in params if p["type"] == "object"]
    if backup is True:
        return objects
    if backup is False:
        return []
    unknown = [n for n in backup if n not in objects]
    if unknown:
        raise TypeError(f"{plugin.name}.{attr}: backup names {', '.join(unknown)}, not object parameters "
                        f"(object parameters: {', '.join(objects) or 'none'})")
    return list(backup)


def _with_backup(method: Callable, description: str, names: list[str]) -> Callable:
    """method, backing up the objects passed as `names` first and restoring them if it raises."""

    def run(scene, **kwargs):
        objects = list({id(o): o for n in names if (o := kwargs.get(n)) is not None}.values())
        done = []
        try:
            for obj in objects:
                scene._begin_change(obj, description)
                done.append(obj)
            result = method(scene, **kwargs)
        except BaseException:
            for obj in reversed(done):
                scene._revert_change(obj)
            raise
        for obj in objects:
            scene._commit_change(obj)
        return result

    return run


def register_plugin_functions(plugin: Plugin) -> list[str]:
    """Registers every @function of a plug-in instance; returns their names."""
    names = []
    for spec, method in function_specs(plugin):
        fn = _with_backup(method, f"{plugin.name}.{spec['name']}", spec["backup"]) if spec["backup"] else method
        _core.register_function(plugin.name, spec["name"], spec["doc"], spec["params"], spec["changes_scene"],
                                spec["long_running"], fn)
        names.append(spec["name"])
    return names

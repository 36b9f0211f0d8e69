"""Base class and decorators for Python plug-ins.

    class Stats(of.Plugin):
        name = "stats"
        description = "mesh statistics"
        interfaces = ("Algorithm",)

        @of.function(changes_scene=False)
        def vertex_count(self, scene, obj: of.DataObject) -> int:
            "Number of vertices."
            return obj.n_vertices

Functions are registered in the C++ function registry, so Python, the CLI,
the app's toolboxes and the script log see them like C++ ones. Parameter
types come from annotations; ranges and choices from ``of.Param`` defaults.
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
    min: float | None = None
    max: float | None = None
    choices: Sequence[str] = field(default_factory=tuple)
    doc: str = ""
    object_type: str = ""


class Plugin:
    """Derive from this to write a Python plug-in.

    Class attributes: ``name`` (unique), ``description``, ``interfaces``
    (e.g. ("Algorithm",)), ``batch_ok`` (works without a GUI). Lifecycle:
    the plug-in manager instantiates the class, registers its ``@function``
    methods, calls ``init()``; ``shutdown()`` runs before unload or reload.
    """

    name: str = ""
    description: str = ""
    version: str = "1.0"
    interfaces: Sequence[str] = ()
    batch_ok: bool = True

    def init(self) -> None:
        """Called once after the plug-in's functions are registered."""

    def shutdown(self) -> None:
        """Called before the plug-in is unloaded or reloaded."""


def function(fn: Callable | None = None, *, changes_scene: bool = True, long_running: bool = False, name: str = ""):
    """Marks a Plugin method as a registered function."""

    def mark(f: Callable) -> Callable:
        f._of_function = {"changes_scene": changes_scene, "long_running": long_running, "name": name or f.__name__}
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
        out.append(({"name": meta["name"], "doc": doc, "params": params, "changes_scene": meta["changes_scene"],
                     "long_running": meta["long_running"]}, method))
    return out


def register_plugin_functions(plugin: Plugin) -> list[str]:
    """Registers every @function of a plug-in instance; returns their names."""
    names = []
    for spec, method in function_specs(plugin):
        _core.register_function(plugin.name, spec["name"], spec["doc"], spec["params"], spec["changes_scene"],
                                spec["long_running"], method)
        names.append(spec["name"])
    return names

"""``scene.plugins.<plugin>.<function>(...)``: registry functions bound to a scene.

Each is a Python function with the real signature of its parameter specs
(names, defaults, annotations; ``background`` and ``progress`` keyword-only)
and a docstring listing them, so ``help()``, Jupyter, IDEs and tab
completion show what it takes. Calls go through the C++ function registry,
which checks types, ranges and choices.
"""
from __future__ import annotations

import inspect
from typing import Any, Callable, Literal

import numpy as np

from . import _core
from .plugin_manager import plugins as _plugin_manager

_ANNOTATIONS: dict[str, Any] = {"bool": bool, "int": int, "float": float, "str": str, "list[int]": list[int],
                                "list[float]": list[float], "dict": dict, "array": np.ndarray, "None": None}


def _annotation(p: dict) -> Any:
    if p["choices"]:
        return Literal[tuple(p["choices"])]
    if p["type"] == "object":
        return getattr(_core, p["object_type"], _core.DataObject) if p["object_type"] else _core.DataObject
    return _ANNOTATIONS.get(p["type"], Any)


def signature(spec: dict) -> inspect.Signature:
    """The Python signature of a registry function's spec (``_core.functions()`` entry)."""
    params, seen_default = [], False
    for p in spec["params"]:
        required = p["required"]
        # A required parameter after one with a default can only be passed by keyword.
        kind = inspect.Parameter.KEYWORD_ONLY if required and seen_default else inspect.Parameter.POSITIONAL_OR_KEYWORD
        seen_default |= not required
        annotation = _annotation(p)
        if not required and p["default"] is None:
            annotation = annotation | None
        params.append(inspect.Parameter(p["name"], kind, default=inspect.Parameter.empty if required else p["default"],
                                        annotation=annotation))
    params.append(inspect.Parameter("background", inspect.Parameter.KEYWORD_ONLY, default=False, annotation=bool))
    params.append(inspect.Parameter("progress", inspect.Parameter.KEYWORD_ONLY, default=None, annotation=bool | None))
    return inspect.Signature(params)


def docstring(spec: dict) -> str:
    lines = [spec["doc"], "", "Parameters:"]
    for p in spec["params"]:
        extra = []
        if p["min"] is not None or p["max"] is not None:
            extra.append(f"range [{p['min']}, {p['max']}]")
        if p["choices"]:
            extra.append("one of " + ", ".join(p["choices"]))
        default = "required" if p["required"] else f"default {p['default']!r}"
        lines.append(f"  {p['name']} ({p['type']}, {default}{'; ' + '; '.join(extra) if extra else ''}): {p['doc']}")
    lines.append("  background (bool, keyword): run as a job and return its Job at once")
    lines.append("  progress (bool or None, keyword): show a progress bar while a long-running call blocks (None: where one can show)")
    return "\n".join(lines)


def bound_function(scene, plugin: str, spec: dict) -> Callable:
    """``scene.plugins.<plugin>.<spec name>``: a function of the spec's signature calling the registry on scene."""
    name = spec["name"]

    def call(*args, background: bool = False, progress: bool | None = None, **kwargs):
        # long_running functions go through the job system: background=True
        # returns a Job at once; otherwise block with a progress bar.
        if background or (spec.get("long_running") and progress is not False):
            job = scene.start_job(plugin, name, *args, **kwargs)
            return job if background else scene._job_result(job, progress)
        return scene._call(plugin, name, *args, **kwargs)

    call.__name__ = name
    call.__qualname__ = f"{plugin}.{name}"
    call.__module__ = __name__
    call.__doc__ = docstring(spec)
    call.__signature__ = signature(spec)
    return call


class PluginNamespace:
    """``scene.plugins.<plugin>``: its functions as attributes."""

    def __init__(self, scene, plugin: str):
        self._scene, self._plugin = scene, plugin

    def __getattr__(self, name: str) -> Callable:
        for spec in _core.functions(self._plugin):
            if spec["name"] == name:
                return bound_function(self._scene, self._plugin, spec)
        names = [f["name"] for f in _core.functions(self._plugin)]
        raise AttributeError(f"plug-in '{self._plugin}' has no function '{name}' (has: {', '.join(names) or 'none'})")

    def __getitem__(self, name: str) -> Callable:
        """``scene.plugins['p']['f']``: functions whose names are not identifiers."""
        return self.__getattr__(name)

    def __dir__(self) -> list[str]:
        return [f["name"] for f in _core.functions(self._plugin)]

    def __repr__(self) -> str:
        return f"<openflipper plug-in {self._plugin}: {', '.join(self.__dir__())}>"


class ScenePlugins:
    """``scene.plugins.<plugin>.<function>(...)``: registry functions bound to a scene."""

    def __init__(self, scene):
        self._scene = scene

    def __getattr__(self, plugin: str) -> PluginNamespace:
        if plugin.startswith("_"):
            raise AttributeError(plugin)
        return self[plugin]

    def __getitem__(self, plugin: str) -> PluginNamespace:
        """``scene.plugins['my-plug in']``: plug-ins whose names are not identifiers (the script log writes them so)."""
        _plugin_manager.ensure_loaded()
        if not _core.functions(plugin):
            known = sorted({f["plugin"] for f in _core.functions("")})
            raise AttributeError(f"no plug-in '{plugin}' with functions is loaded (loaded: {', '.join(known) or 'none'})")
        return PluginNamespace(self._scene, plugin)

    def __dir__(self) -> list[str]:
        _plugin_manager.ensure_loaded()
        return sorted({f["plugin"] for f in _core.functions("")})

"""Scene: the objects, their events and the script log.

Every call here that changes the scene appends the exact Python line that
reproduces it to ``scene.script_log()``; ``Scene().replay(lines)`` rebuilds
the same scene bit for bit.
"""
from __future__ import annotations

import os
from typing import Iterable

import numpy as np

from . import _core
from .history import HistoryMixin
from .plugin_functions import ScenePlugins
from .plugin_manager import plugins as _plugin_manager
from .rendering import RenderingMixin
from .selection import SelectionMixin
from .serialize import encode_object


class Scene(RenderingMixin, SelectionMixin, HistoryMixin, _core._Scene):
    """A set of objects with its own events and script log.

    Several scenes may live in one process; ``openflipper.default_scene()``
    is the one scripts and ``of.load`` use.
    """

    def __init__(self) -> None:
        super().__init__()
        self.plugins = ScenePlugins(self)

    # -- objects ------------------------------------------------------------
    def load(self, path: str | os.PathLike, *, force_triangles: bool = False, as_type: str = "") -> _core.DataObject:
        """Loads a file through the file plug-ins and adds it; raises FileFormatError on bad input."""
        _plugin_manager.ensure_loaded()
        path = os.fspath(path)
        obj = self._load(path, force_triangles, as_type)
        args = [repr(os.path.abspath(path))]
        if force_triangles:
            args.append("force_triangles=True")
        if as_type:
            args.append(f"as_type={as_type!r}")
        self._log_command(f"scene.load({', '.join(args)})")
        return obj

    def save(self, obj: _core.DataObject, path: str | os.PathLike, *, binary: bool = True) -> None:
        """Writes obj atomically (temporary file + rename); the format follows the extension."""
        _plugin_manager.ensure_loaded()
        self._check_mine(obj)
        self._save(obj.id, os.fspath(path), binary)

    def add(self, obj: _core.DataObject, parent: _core.DataObject | None = None) -> _core.DataObject:
        """Adds an object built in Python (e.g. TriangleMesh.from_arrays)."""
        if not isinstance(obj, _core.DataObject):
            raise TypeError(f"scene.add needs an openflipper object, got {type(obj).__name__}")
        if isinstance(obj, _core.Group):
            expr = "of.Group()"
            if obj.name:
                expr = f"scene._named(of.Group(), {obj.name!r})"
        else:
            expr = encode_object(obj)
        parent_id = -1 if parent is None else self._check_mine(parent).id
        self._add(obj, parent_id)
        self._log_command(f"scene.add({expr}{'' if parent is None else f', scene.object({parent_id})'})")
        return obj

    @staticmethod
    def _named(obj: _core.DataObject, name: str) -> _core.DataObject:
        obj.name = name
        return obj

    def add_group(self, name: str = "group", parent: _core.DataObject | None = None) -> _core.Group:
        """Creates and adds an empty Group."""
        g = _core.Group()
        g.name = name
        return self.add(g, parent)

    def set_parent(self, obj: _core.DataObject, group: _core.DataObject | None) -> None:
        gid = -1 if group is None else self._check_mine(group).id
        self._set_parent(self._check_mine(obj).id, gid)
        self._log_command(f"scene.set_parent(scene.object({obj.id}), {'None' if group is None else f'scene.object({gid})'})")

    def remove(self, obj: _core.DataObject) -> None:
        """Removes obj (and a group's children); handles to it then raise ObjectDeletedError."""
        oid = self._check_mine(obj).id
        self._remove(oid)
        self._log_command(f"scene.remove(scene.object({oid}))")

    def clear(self) -> None:
        self._clear()
        self._log_command("scene.clear()")

    @property
    def objects(self) -> list[_core.DataObject]:
        """All objects, in id order."""
        return [self.object(i) for i in self.ids()]

    def find(self, name: str) -> _core.DataObject:
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(f"no object named {name!r}")

    def updated(self, obj: _core.DataObject, what: _core.Update | int = _core.Update.ALL) -> None:
        """Announces that obj changed through a numpy view (same as obj.update(what))."""
        self._check_mine(obj).update(what)

    def bounding_box(self):
        """(min, max) of all visible objects with their transforms, or None."""
        return self._bounding_box()

    def _check_mine(self, obj: _core.DataObject) -> _core.DataObject:
        if obj.deleted:
            raise _core.ObjectDeletedError(f"{obj!r} was removed from its scene")
        if not self.contains(obj.id) or self.object(obj.id) is not obj:
            raise ValueError(f"{obj!r} is not in this scene")
        return obj

    # -- functions and scripts ----------------------------------------------
    def _call(self, plugin: str, name: str, *args, **kwargs):
        _plugin_manager.ensure_loaded()
        return super()._call(plugin, name, *args, **kwargs)

    def replay(self, lines: Iterable[str]) -> None:
        """Runs script-log lines on this scene (``scene`` and ``of`` are bound)."""
        import openflipper

        env = {"scene": self, "of": openflipper, "np": np}
        for number, line in enumerate(lines, 1):
            try:
                exec(compile(line, f"<script line {number}>", "exec"), env)
            except Exception as exc:
                raise type(exc)(f"replaying line {number} ({line[:80]}...): {exc}") from exc

    def run_script(self, path: str | os.PathLike, argv: list[str] | None = None) -> dict:
        """Runs a Python script with ``scene``, ``of`` and ``argv`` bound; returns its globals."""
        import openflipper

        path = os.fspath(path)
        with open(path, encoding="utf-8") as f:
            code = compile(f.read(), path, "exec")
        env = {"__name__": "__main__", "__file__": path, "scene": self, "of": openflipper, "argv": list(argv or [])}
        exec(code, env)
        return env

    @property
    def network(self):
        """This scene's network: ``scene.network.start(role=..., bind=..., connect=[...], keys=...)``.

        pyzmq loads on first use (openflipper.net)."""
        from .net import scene_network

        return scene_network(self)

    def __repr__(self) -> str:
        return f"<openflipper.Scene with {len(self.ids())} objects>"


_default: Scene | None = None


def default_scene() -> Scene:
    """The process-wide scene scripts and ``of.load`` use."""
    global _default
    if _default is None:
        _default = Scene()
    return _default


def reset_default_scene() -> Scene:
    """Replaces the default scene by a fresh one (batch runs, tests)."""
    global _default
    _default = Scene()
    return _default


def load(path: str | os.PathLike, **kwargs) -> _core.DataObject:
    """Loads a file into the default scene."""
    return default_scene().load(path, **kwargs)

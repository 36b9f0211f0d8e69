"""Scene: the objects, their events and their recorded commands.

Every call that changes the scene records one command in the scene's C++
recorder (``scene.commands()``, typed and numbered; ``scene.script_log()``
renders them as Python lines). ``Scene().replay(...)`` interprets them
(never runs text) and rebuilds the same scene bit for bit.
"""
from __future__ import annotations

import os
import weakref

from . import _core
from .animation import AnimationMixin
from .history import HistoryMixin
from .plugin_functions import ScenePlugins
from .plugin_manager import plugins as _plugin_manager
from .rendering import RenderingMixin
from .selection import SelectionMixin
from .script_log import commands_from


class Scene(RenderingMixin, SelectionMixin, HistoryMixin, AnimationMixin, _core._Scene):
    """A set of objects with its own events and script log.

    ``scene.plugins`` is the entry to every algorithm: ``scene.plugins.<plugin>.<function>(...)``
    (``dir(scene.plugins)`` lists the plug-ins, ``help(scene.plugins.decimater.decimate)`` shows a
    function's parameters), e.g. ``scene.plugins.smoother.smooth(mesh, iterations=10)``. Objects
    come from ``load``/``add``; ``select`` selects, ``view``/``snapshot``/``show`` render, ``undo``
    and ``redo`` step back, ``commands``/``script_log``/``replay`` are the recorded history.

    Several scenes may live in one process; ``openflipper.default_scene()``
    is the one scripts and ``of.load`` use.
    """

    def __init__(self) -> None:
        super().__init__()
        self.plugins = ScenePlugins(self)
        _scenes.add(self)

    # -- objects ------------------------------------------------------------
    def load(self, path: str | bytes | os.PathLike, *, force_triangles: bool = False, as_type: str = "") -> _core.DataObject:
        """Loads a file through the file plug-ins and adds it; raises FileFormatError on bad input.

        Paths follow Python's filesystem encoding (a str from os.listdir, with surrogate escapes, works)."""
        _plugin_manager.ensure_loaded()
        return self._load(os.path.abspath(os.fspath(path)), force_triangles, as_type)

    def save(self, obj: _core.DataObject, path: str | bytes | os.PathLike, *, binary: bool = True) -> None:
        """Writes obj atomically (a fresh temporary file beside it, then a rename); the format follows the extension.

        A symlink is written through (its target file is replaced), the file keeps its permission bits, and of
        concurrent saves of one path the last one wins. Operating-system errors raise the OSError subclass of
        their errno (PermissionError, IsADirectoryError...) naming path; a path with a NUL character raises ValueError."""
        _plugin_manager.ensure_loaded()
        self._check_mine(obj)
        self._save(obj.id, os.fspath(path), binary)

    def add(self, obj: _core.DataObject, parent: _core.DataObject | None = None) -> _core.DataObject:
        """Adds an object built in Python (e.g. TriangleMesh.from_arrays); recorded with its data.

        A parent that is not a Group of this scene raises and adds nothing."""
        if not isinstance(obj, _core.DataObject):
            raise TypeError(f"scene.add needs an openflipper object, got {type(obj).__name__}")
        _plugin_manager.ensure_loaded()  # the type's hooks encode it for the log
        parent_id = -1 if parent is None else self._check_mine(parent).id
        self._add(obj, parent_id)
        return obj

    def add_group(self, name: str = "group", parent: _core.DataObject | None = None) -> _core.Group:
        """Creates and adds an empty Group."""
        g = _core.Group()
        g.name = name
        return self.add(g, parent)

    def set_parent(self, obj: _core.DataObject, group: _core.DataObject | None) -> None:
        gid = -1 if group is None else self._check_mine(group).id
        self._set_parent(self._check_mine(obj).id, gid)

    def remove(self, obj: _core.DataObject) -> None:
        """Removes obj (and a group's children); handles to it then raise ObjectDeletedError."""
        self._remove(self._check_mine(obj).id)

    def clear(self) -> None:
        self._clear()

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
    def _call(self, plugin: str, name: str, /, *args, **kwargs):  # positional-only: a function may have a 'name' parameter
        _plugin_manager.ensure_loaded()
        return super()._call(plugin, name, *args, **kwargs)

    def replay(self, source) -> dict[int, int]:
        """Replays recorded commands on this scene and returns {recorded id: id here} of the objects it created.

        source: Command objects (``scene.commands()``), their JSON (dicts, a JSON list or
        JSON-lines text) or script-log lines (a list of str, or one text). Replay interprets
        the commands (registered functions with their parameters checked against this
        process's specs, encoded arrays); it never runs text: a line that is not one of the
        recorder's forms is refused with ScriptLogError naming it, before anything runs. The
        objects a log created are mapped to the ones this replay creates, so a scene that
        already holds objects keeps them untouched; a command naming any other object is
        refused. A failing command raises its own exception type, with the line or command
        number added, and leaves the commands before it applied.
        """
        _plugin_manager.ensure_loaded()
        commands = commands_from(source)
        replayer = _core._Replayer(self)
        for where, command in commands:
            try:
                replayer.run(command)
            except Exception as exc:
                _raise_with_place(exc, where)
        return dict(replayer.mapping)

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


def _raise_with_place(exc: Exception, where: str):
    """Re-raises exc as its own type with the place added to the message (or as a note where the type takes other arguments)."""
    message = f"replaying {where}: {exc}"
    if not isinstance(exc, OSError) and len(exc.args) == 1 and isinstance(exc.args[0], str):
        try:
            again = type(exc)(message)
        except Exception:
            again = None
        if again is not None and str(again) == message:
            raise again from exc
    exc.add_note(f"while replaying {where}")
    raise exc


_default: Scene | None = None
_scenes: "weakref.WeakSet[Scene]" = weakref.WeakSet()


def scene_of(obj: _core.DataObject) -> Scene:
    """The living Scene that holds obj; ValueError when none does."""
    for scene in list(_scenes):
        if scene.contains(obj.id) and scene.object(obj.id) is obj:
            return scene
    raise ValueError(f"{obj!r} is in no scene (scene.add it first)")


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

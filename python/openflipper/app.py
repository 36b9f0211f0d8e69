"""The desktop app (``openflipper-app``, ``openflipper app``) and ``of.app`` inside it.

    openflipper-app bunny.off armadillo.ply --script setup.py -- script args

Scripts that run in the app (``--script``, the Python console, the script
editor) reach it as ``of.app``::

    of.app.scene                    # the Scene the window shows (of.default_scene())
    of.app.view                     # the window's View (as scene.view()): layout, viewports, snapshot, pick, select
    of.app.view.layout = "quad"     # "single", "horizontal", "vertical", "quad" (the same as of.app.window.layout)
    of.app.view.viewports[1]        # a Viewport: camera, renderer, draw_mode, snapshot, pick, select
    of.app.window.snapshot("w.png") # the whole window, (H, W, 4) uint8 and a PNG
    of.app.process_events()         # lets the window repaint and deliver queued events
    of.app.window.load_ui("panel.ui", dock="right")   # panels, toolboxes (of.ui), menu actions from scripts
    of.app.save_session("s.ofs")    # objects, selections, layout, cameras; of.app.restore_session("s.ofs")
    of.app.quit(0)

Outside the app these raise RuntimeError. Importing this module loads no Qt;
the native part (``openflipper._app``, Qt 6) loads in :func:`main`.
"""
from __future__ import annotations

import argparse
import code
import glob
import importlib.machinery
import importlib.util
import os
import rlcompleter
import sys
from typing import Sequence

from . import _core, app_log, app_session
from .view import View

_instance = None  # the running native App (openflipper._app.App), set by main()
_FORWARDED = ("scene", "view", "window", "test", "quit", "process_events", "wait_jobs")


def __getattr__(name: str):
    if name in _FORWARDED:
        if _instance is None:
            raise RuntimeError(f"of.app.{name}: not running inside the desktop app (start it with "
                               "`openflipper-app` or `openflipper app`)")
        return getattr(_instance, name)
    raise AttributeError(f"module 'openflipper.app' has no attribute '{name}'")


def __dir__() -> list[str]:
    """What scripts use (completion in the app's console): the app's objects, not this module's imports."""
    return sorted({*_FORWARDED, "running", "main", "Console", "save_session", "restore_session"})


def running() -> bool:
    """True inside the desktop app."""
    return _instance is not None


def _running_app():
    if _instance is None:
        raise RuntimeError("not running inside the desktop app (start it with `openflipper-app` or `openflipper app`)")
    return _instance


def save_session(path) -> None:
    """Writes the app's objects (with selections), layout and viewports (cameras, renderers, ...) to a JSON file."""
    app_session.save(_running_app(), path)


def restore_session(path) -> None:
    """Replaces the app's objects and views with a session written by save_session (File > Open session)."""
    app_session.restore(_running_app(), path)


class Console:
    """The console's interpreter: InteractiveConsole semantics (multi-line
    blocks end with an empty line), rlcompleter completion, one namespace
    shared by the console and the script editor."""

    def __init__(self, namespace: dict):
        self.namespace = namespace
        self._console = code.InteractiveConsole(namespace, filename="<console>")
        self._completer = rlcompleter.Completer(namespace)

    def push(self, line: str) -> bool:
        """Runs one input line; True while a block needs more lines."""
        return self._console.push(line)

    def reset(self) -> None:
        self._console.resetbuffer()

    def complete(self, text: str) -> list[str]:
        """Completions of the identifier (dotted name) text ends with."""
        start = len(text)
        while start > 0 and (text[start - 1].isalnum() or text[start - 1] in "._"):
            start -= 1
        word = text[start:]
        out, state = [], 0
        while True:
            try:
                c = self._completer.complete(word, state)
            except Exception:  # an attribute lookup may raise anything
                c = None
            if c is None or state > 500:
                break
            if c not in out:
                out.append(c)
            state += 1
        return [text[:start] + c for c in out]

    def run_source(self, source: str, filename: str) -> None:
        """Runs a whole script (the editor's Run) in the console namespace; exceptions propagate."""
        self.namespace["__file__"] = filename
        exec(compile(source, filename, "exec"), self.namespace)


def _selectable(scene, obj, primitive: str, metaphor: str | None = None) -> bool:
    prims = scene.selectors().get(obj.type_name, {})
    return primitive in prims and (metaphor is None or metaphor in prims[primitive])


def interactive_select(viewport: int, primitive: str, metaphor: str, mode: str, polygon, point, radius: float,
                       max_angle: float) -> dict:
    """What a mouse selection in the window does: ``scene.select`` on the target
    objects (lassos) or on the target object under the point (the other
    metaphors), so the log holds the explicit index lists. Returns {object id: count}."""
    from .logging_bridge import log

    view = _instance.view.viewports[viewport]
    scene = view.scene
    kwargs = {"view": view, "mode": mode}
    if metaphor.endswith("lasso"):
        targets = [o for o in scene.objects if o.target and _selectable(scene, o, primitive, metaphor)]
        kwargs["polygon"] = [tuple(p) for p in polygon]
    else:
        hit = view.pick(*point)
        if hit is None or not hit.object.target or not _selectable(scene, hit.object, primitive, metaphor):
            return {}
        targets = [hit.object]
        kwargs["point"] = tuple(point)
        if metaphor == "sphere":
            kwargs["radius"] = radius
        if metaphor == "flood_fill":
            kwargs["max_angle"] = max_angle
    out = {}
    for obj in targets:
        try:
            out[obj.id] = len(scene.select(obj, metaphor, primitive, **kwargs))
        except (ValueError, IndexError) as exc:  # e.g. a lasso of fewer than 3 points: nothing changed
            log(30, "selection", f"{metaphor} on {obj.name}: {exc}")
    return out


def selection_operation(op: str, primitive: str) -> None:
    """The toolbar's all / none / invert on every target object that has the primitive."""
    scene = _instance.scene
    fn = {"all": "select_all", "none": "clear_selection", "invert": "invert_selection"}[op]
    for obj in scene.objects:
        if obj.target and _selectable(scene, obj, primitive):
            getattr(scene.plugins.selection, fn)(obj, primitive=primitive)


def _parse(argv: Sequence[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="openflipper-app", description="openflipper desktop app (Qt 6)")
    p.add_argument("files", nargs="*", help="mesh / point-cloud files to load")
    p.add_argument("--script", metavar="S.py", help="Python script to run once the window is shown (of.app is bound)")
    p.add_argument("--quit", action="store_true", help="quit when the script ends (exit code 1 if it raised)")
    p.add_argument("--size", default="1200x800", metavar="WxH", help="window size (default 1200x800)")
    p.add_argument("--layout", default="", choices=["single", "horizontal", "vertical", "quad"],
                   help="viewport split (default: the last session's, else single)")
    p.add_argument("--plugins", metavar="NAMES", help="load only these plug-ins (comma-separated)")
    p.add_argument("--disable", metavar="NAMES", help="do not load these plug-ins (comma-separated)")
    argv = list(argv)
    rest = argv[argv.index("--") + 1:] if "--" in argv else []  # after "--": the script's own argv
    args = p.parse_args(argv[:len(argv) - len(rest) - (1 if "--" in argv else 0)])
    args.script_args = rest
    try:
        w, h = (int(v) for v in args.size.lower().split("x"))
        if w <= 0 or h <= 0:
            raise ValueError
    except ValueError:
        p.error(f"--size must be WxH with positive integers, got {args.size!r}")
    args.width, args.height = w, h
    return args


def _names(text: str | None) -> set[str] | None:
    return None if text is None else {n.strip() for n in text.split(",") if n.strip()}


def _native():
    """openflipper._app; in development builds (scripts/dev_link.sh) it sits beside _core's real file."""
    try:
        from . import _app  # type: ignore[attr-defined]

        return _app
    except ImportError as exc:
        folder = os.path.dirname(os.path.realpath(_core.__file__))
        found = [p for s in importlib.machinery.EXTENSION_SUFFIXES for p in glob.glob(os.path.join(folder, "_app" + s))]
        if not found:
            raise ImportError(f"the desktop app is not built (no openflipper._app beside {_core.__file__}: "
                              "Qt 6 was missing at build time; Debian: qt6-base-dev)") from exc
        spec = importlib.util.spec_from_file_location(f"{__package__}._app", found[0])
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module
        spec.loader.exec_module(module)
        return module


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the desktop app until its window closes; returns the exit code."""
    global _instance
    import openflipper as of

    args = _parse(sys.argv[1:] if argv is None else argv)
    if sys.platform.startswith("linux") and not any(os.environ.get(v) for v in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")):
        # Qt would abort the process; say what is missing instead.
        print("openflipper-app: no display (DISPLAY is not set); run it in a desktop session or under "
              "xvfb-run (Debian: xvfb)", file=sys.stderr)
        return 2
    native = _native()
    # From here on the log widget gets every record, plug-in load errors included, though it comes later.
    native.capture_log()
    log_handler = app_log.install(native.log_record)
    try:
        of.plugins.configure(only=_names(args.plugins), disabled=_names(args.disable) or set(), batch_mode=False)
    except RuntimeError:  # already loaded in this process (`openflipper app` after other work): keep them
        if args.plugins is not None or args.disable is not None:
            app_log.uninstall(log_handler)
            raise
    of.plugins.ensure_loaded()  # before the window: its toolboxes and menus list what loaded
    scene = of.default_scene()
    namespace = {"__name__": "__console__", "of": of, "scene": scene, "np": __import__("numpy")}
    app = native.App(scene, Console(namespace), View.attached, args.width, args.height, args.layout)
    _instance = app
    namespace["app"] = app
    try:
        return app.run(list(args.files), args.script or "", [args.script or "", *args.script_args], args.quit)
    finally:
        app_log.uninstall(log_handler)
        _instance = None
        namespace.clear()  # breaks app -> console -> namespace -> app: Qt goes down now, not at interpreter exit
        del app

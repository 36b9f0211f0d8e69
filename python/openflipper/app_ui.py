"""Who owns the UI scripts add to the desktop app, and plug-in UI across reloads.

A Python plug-in adds its panels and actions in ``init_ui(window)``; the
app calls it once the window is up, and again whenever the plug-in is
(re)loaded later. Everything made inside that call carries the plug-in's
name as its owner, so when the plug-in stops (``of.plugins.reload``, an
unload) the app removes it, and the new instance's ``init_ui`` builds it
again. UI made anywhere else (a script, the console) belongs to no one
and stays until removed (``panel.remove()``, ``of.app.window.remove_ui()``).
"""
from __future__ import annotations

import contextlib
import logging

from .plugin import Plugin
from .plugin_manager import plugins

_log = logging.getLogger("openflipper.ui")
_owner = ""  # the plug-in whose init_ui runs (GUI thread only: of.app refuses other threads)


def current_owner() -> str:
    """The plug-in whose init_ui is running, '' outside one."""
    return _owner


@contextlib.contextmanager
def owned_by(name: str):
    global _owner
    outer, _owner = _owner, name
    try:
        yield
    finally:
        _owner = outer


def _window():
    from . import app

    return app.window if app.running() else None


def _start_ui(name: str, plugin: Plugin, window) -> None:
    if type(plugin).init_ui is Plugin.init_ui:
        return
    with owned_by(name):
        try:
            plugin.init_ui(window)
        except Exception as exc:  # half-built UI goes with the error
            window.remove_ui(name)
            _log.error("plug-in %s: init_ui failed: %s: %s", name, type(exc).__name__, exc)


def _on_plugin(event: str, name: str, plugin: Plugin) -> None:
    window = _window()
    if window is None:
        return
    if event == "started":
        _start_ui(name, plugin, window)
    elif event == "stopped":
        window.remove_ui(name)


def window_ready() -> None:
    """Called by the app once its window is up: builds the loaded plug-ins' UI and follows later (re)loads."""
    window = _window()
    for name in plugins.names():
        try:
            plugin = plugins.python_plugin(name)
        except KeyError:  # a C++ plug-in
            continue
        _start_ui(name, plugin, window)
    plugins.add_listener(_on_plugin)


def window_closed() -> None:
    plugins.remove_listener(_on_plugin)

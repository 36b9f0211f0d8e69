"""C++ log records go to Python's ``logging`` (logger "openflipper.<source>")."""
from __future__ import annotations

import atexit
import logging

from . import _core

_sink_id: int | None = None


# Marks the records forwarded from C++, so a handler that also sees the C++ logger (the app's log widget) skips them.
FORWARDED = "openflipper_native"


def _forward(level: int, source: str, message: str) -> None:
    logging.getLogger(f"openflipper.{source}").log(level, message, extra={FORWARDED: True})


def install_log_bridge() -> None:
    """Routes C++ log records to Python logging (idempotent)."""
    global _sink_id
    if _sink_id is not None:
        return
    _sink_id = _core.add_log_sink(_forward)
    # Remove the sink before the interpreter tears down logging.
    atexit.register(_remove)


def _remove() -> None:
    global _sink_id
    if _sink_id is not None:
        _core.remove_log_sink(_sink_id)
        _sink_id = None


def log(level: int, source: str, message: str) -> None:
    """Logs through the C++ logger (so every sink, the app's too, sees it)."""
    _core.log(level, source, message)

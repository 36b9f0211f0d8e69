"""Python's ``logging`` in the desktop app's log widget.

The app installs :class:`LogWidgetHandler` on the root logger before
plug-ins load; every record that passes its logger's level reaches the
widget with its level and logger name (records of earlier start-up wait
in the app's backlog until the widget exists). Records the log bridge
forwards from the C++ logger are skipped: the widget has them already.
"""
from __future__ import annotations

import logging
from typing import Callable

from .logging_bridge import FORWARDED


class LogWidgetHandler(logging.Handler):
    def __init__(self, push: Callable[[int, str, str], None]):
        super().__init__(logging.NOTSET)
        self._push = push

    def emit(self, record: logging.LogRecord) -> None:
        if getattr(record, FORWARDED, False):
            return
        try:
            self._push(record.levelno, record.name, self.format(record))
        except Exception:
            self.handleError(record)


def install(push: Callable[[int, str, str], None]) -> list[logging.Handler]:
    """Adds the widget's handler to the root logger; where nothing else handled records, warnings keep going to
    stderr as logging's last resort sent them."""
    root = logging.getLogger()
    handlers: list[logging.Handler] = [LogWidgetHandler(push)]
    if not root.handlers:
        handlers.append(logging.StreamHandler())
        handlers[-1].setLevel(logging.WARNING)
    for h in handlers:
        root.addHandler(h)
    return handlers


def uninstall(handlers: list[logging.Handler]) -> None:
    for h in handlers:
        logging.getLogger().removeHandler(h)

"""Jobs, undo and redo on a Scene (see the algorithms issue)."""
from __future__ import annotations


class HistoryMixin:
    """Scene methods from the history module (undo, redo, ...)."""

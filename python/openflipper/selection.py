"""Scene-level selection (see selection issue)."""
from __future__ import annotations


class SelectionMixin:
    """Scene methods from the selection module (select, ...)."""

"""Selection and picking methods of a View (see selection issue)."""
from __future__ import annotations


class ViewSelectionMixin:
    """Methods View gets from the selection module (pick, ...)."""

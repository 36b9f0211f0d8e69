"""Jobs, undo and redo on a Scene.

Every algorithm call records the object's state before it changes it, so
``scene.undo(obj)`` restores it bit for bit (same object, same handle) and
``scene.redo(obj)`` re-applies the change. The history is per object and
bounded in memory (``scene.set_undo_limits``).
"""
from __future__ import annotations

from typing import Any

from .jobs import Job, run_blocking


class HistoryMixin:
    """Scene methods from the history module (undo, redo, jobs)."""

    def undo(self, obj) -> None:
        """Restores obj to its state before its last change; raises ValueError if there is none.

        Logged as ``scene.undo(scene.object(N))``.
        """
        self._undo(obj)

    def redo(self, obj) -> None:
        """Re-applies the last undone change of obj; raises ValueError if there is none."""
        self._redo(obj)

    def start_job(self, plugin: str, name: str, *args, **kwargs) -> Job:
        """Runs ``scene.plugins.<plugin>.<name>(...)`` on a worker thread; returns its Job."""
        from .plugin_manager import plugins as _plugin_manager

        _plugin_manager.ensure_loaded()
        return Job(self._start_job(plugin, name, *args, **kwargs))

    def run_job(self, plugin: str, name: str, *args, progress: bool | None = None, **kwargs) -> Any:
        """Runs a function as a job and waits, with a progress bar where one can show; Ctrl-C cancels."""
        return run_blocking(self.start_job(plugin, name, *args, **kwargs), progress)

    @staticmethod
    def _job_result(job: Job, progress: bool | None) -> Any:
        return run_blocking(job, progress)

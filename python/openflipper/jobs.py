"""Jobs: registry functions running on a worker thread.

``scene.plugins.decimater.decimate(obj, vertices=1000, background=True)``
returns a :class:`Job` at once; without ``background`` the call blocks and,
in a terminal or notebook, shows a tqdm progress bar. Ctrl-C cancels the
job; a cancelled job leaves its object exactly as it was.
"""
from __future__ import annotations

import atexit
import math
import os
import sys
from typing import Any

from . import _core

Cancelled = _core.Cancelled

# A script that ends without job.wait(): its jobs are cancelled and joined before the interpreter goes away
# (a job still running then would use freed registries or a finalized interpreter).
atexit.register(_core._shutdown_jobs)


class Job:
    """Handle of a running function: progress, cancel(), wait(), result()."""

    def __init__(self, handle: "_core._Job"):
        self._handle = handle

    @property
    def id(self) -> int:
        return self._handle.id

    @property
    def name(self) -> str:
        """'plugin.function'."""
        return self._handle.name

    @property
    def progress(self) -> float:
        """Fraction done, 0..1."""
        return self._handle.progress

    @property
    def stage(self) -> str:
        return self._handle.stage

    @property
    def state(self) -> str:
        """'running', 'finished', 'failed' or 'cancelled'."""
        return self._handle.state

    def done(self) -> bool:
        return self._handle.done

    def cancel(self) -> None:
        """Asks the job to stop at its next check; its object is left unchanged."""
        self._handle.cancel()

    def wait(self, timeout: float | None = None) -> bool:
        """Waits up to timeout seconds (None or inf: until done; ValueError for NaN or < 0); True once done."""
        return self._handle.wait(_timeout_seconds(timeout))

    def result(self, timeout: float | None = None) -> Any:
        """The function's value; re-raises its exception (Cancelled when cancelled). timeout as for wait()."""
        if timeout is not None and not self.wait(timeout):
            raise TimeoutError(f"job {self.name} still running after {timeout} s")
        return self._handle.result()

    def __repr__(self) -> str:
        return f"<Job {self.id} {self.name} {self.state} {self.progress:.0%}>"


def _timeout_seconds(timeout: float | None) -> float:
    """The C++ wait's argument: -1 waits until done."""
    if timeout is None:
        return -1.0
    t = float(timeout)
    if math.isnan(t) or t < 0:
        raise ValueError(f"timeout must be None or a number of seconds >= 0, got {timeout!r}")
    return -1.0 if math.isinf(t) else t


def _progress_wanted() -> bool:
    if os.environ.get("OPENFLIPPER_PROGRESS", "").lower() in ("0", "false", "no", "off"):
        return False
    if "ipykernel" in sys.modules:
        return True
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


def run_blocking(job: Job, show_progress: bool | None = None) -> Any:
    """Waits for job showing a progress bar (terminals, notebooks); Ctrl-C cancels it."""
    if show_progress is None:
        show_progress = _progress_wanted()
    bar = None
    try:
        if show_progress:
            from tqdm.auto import tqdm

            # delay: quick calls never show a bar.
            bar = tqdm(total=1000, desc=job.name, delay=0.5, leave=False,
                       bar_format="{l_bar}{bar}| {elapsed}<{remaining}")
        while not job.wait(0.1):
            if bar is not None:
                bar.n = int(job.progress * 1000)
                bar.set_postfix_str(job.stage, refresh=False)
                bar.refresh()
    except KeyboardInterrupt:
        job.cancel()
        job.wait()
        raise
    finally:
        if bar is not None:
            bar.close()
    return job.result()

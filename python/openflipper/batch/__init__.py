"""Batch work over many files: a script per file on a local process pool or a Dask cluster.

    openflipper batch SCRIPT FILES... -o OUTDIR [--workers N | --scheduler tcp://host:8786]

See :func:`run_batch` (runner.py) and, for what a script sees, task.py.
"""
from __future__ import annotations

from .runner import output_names, plan, run_batch
from .summary import Summary
from .task import MANIFEST, BatchTask, is_complete, run_task

__all__ = ["MANIFEST", "BatchTask", "Summary", "is_complete", "output_names", "plan", "run_batch", "run_task"]

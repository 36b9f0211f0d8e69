"""Runs a script over many files on a local process pool or a Dask distributed cluster.

    from openflipper.batch import run_batch
    summary = run_batch("smooth.py", files, "out", workers=2)                 # local processes
    summary = run_batch("smooth.py", files, "out", scheduler="tcp://host:8786")  # Dask

Both paths submit the same :class:`BatchTask` objects to the same
:func:`run_task`; a Dask cluster's workers need openflipper installed and
the input files and OUTDIR on a file system they share with this process.
"""
from __future__ import annotations

import hashlib
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from multiprocessing import get_context
from typing import Callable, Iterable, Sequence

from .summary import Summary
from .task import BatchTask, is_complete, run_task


def output_names(files: Sequence[str]) -> list[str]:
    """A folder name per input: its file name, with a hash of its path where two names clash.

    Depends only on the set of inputs (not their order), so a rerun finds the same folders."""
    paths = [os.path.abspath(f) for f in files]
    count: dict[str, int] = {}
    for p in paths:
        count[os.path.basename(p)] = count.get(os.path.basename(p), 0) + 1
    names = []
    for p in paths:
        base = os.path.basename(p)
        names.append(base if count[base] == 1 else f"{base}-{hashlib.sha256(p.encode()).hexdigest()[:8]}")
    return names


def plan(script: str, files: Sequence[str], outdir: str, args: Sequence[str] = (), threads: int = 0,
         plugins: Iterable[str] | None = None) -> list[BatchTask]:
    """The tasks of a batch; raises FileNotFoundError for a missing script or input."""
    with open(script, encoding="utf-8") as f:
        source = f.read()
    unique = list(dict.fromkeys(os.path.abspath(f) for f in files))
    for path in unique:
        if not os.path.isfile(path):
            raise FileNotFoundError(f"batch input not found: {path}")
    outdir = os.path.abspath(outdir)
    chosen = None if plugins is None else frozenset(plugins)
    return [BatchTask(os.path.abspath(script), source, path, os.path.join(outdir, name), tuple(args), threads, chosen)
            for path, name in zip(unique, output_names(unique))]


def _progress(total: int, enabled: bool | None):
    from tqdm import tqdm

    return tqdm(total=total, unit="file", desc="batch", disable=(not sys.stderr.isatty()) if enabled is None else not enabled)


def _crash_record(task: BatchTask, why: str) -> dict:
    return {"file": task.input_path, "output_dir": task.output_dir, "status": "error", "outputs": [], "result": None,
            "error": why, "seconds": 0.0, "worker": None}


def _run_local(tasks: list[BatchTask], workers: int, done: Callable[[dict], None]) -> None:
    """A pool of `workers` processes. A worker that dies (a crash, kill -9) breaks the pool:
    the unfinished files then run one process at a time, so the file that kills it is named."""
    context = get_context("spawn")  # the parent's threads (TBB, jobs) must not be forked
    pending = list(tasks)
    alone = False
    while pending:
        width = 1 if alone else workers
        with ProcessPoolExecutor(max_workers=width, mp_context=context) as pool:
            futures = {pool.submit(run_task, t): t for t in (pending[:1] if alone else pending)}
            broken = []
            for fut in as_completed(futures):
                task = futures[fut]
                try:
                    done(fut.result())
                except BrokenProcessPool:
                    broken.append(task)
        finished = set(futures.values()) - set(broken)
        if alone and broken:
            done(_crash_record(broken[0], "the worker process died while running this file (a crash or a kill)"))
            finished |= set(broken)
        pending = [t for t in pending if t not in finished]
        alone = alone or bool(broken)


def _run_dask(tasks: list[BatchTask], scheduler: str, done: Callable[[dict], None]) -> None:
    from distributed import Client, as_completed as dask_completed

    with Client(scheduler, set_as_default=False) as client:
        futures = client.map(run_task, tasks, pure=False)
        by_key = {f.key: t for f, t in zip(futures, tasks)}
        # with_results: each result is fetched by the client's event loop as its task ends, not by a
        # blocking round trip per file from this thread (which the other workers' results waited behind).
        for fut, result in dask_completed(futures, loop=client.loop, with_results=True, raise_errors=False):
            if fut.status == "finished":
                done(result)
            else:  # KilledWorker, a lost connection, cancelled: this file failed
                exc = result[1] if isinstance(result, tuple) else result
                done(_crash_record(by_key[fut.key], f"the Dask worker failed: {type(exc).__name__}: {exc}"))


def largest_first(tasks: list[BatchTask]) -> list[BatchTask]:
    """The tasks by input size, largest first (stable): the last files to start are the quick
    ones, so no worker waits long at the end for another's big file."""
    return sorted(tasks, key=lambda t: -os.path.getsize(t.input_path))


def run_batch(script: str, files: Sequence[str], outdir: str, *, workers: int | None = None,
              scheduler: str | None = None, args: Sequence[str] = (), threads: int | None = None,
              plugins: Iterable[str] | None = None, progress: bool | None = None, force: bool = False) -> Summary:
    """Runs script on each file; writes OUTDIR/<name>/ per file and OUTDIR/summary.json.

    workers: local processes (default: the CPU count); scheduler: a Dask scheduler address
    instead; threads: the kernels' threads per worker (default: CPUs / workers, at least 1);
    force: rerun files whose outputs are complete (otherwise they are skipped).
    The local pool starts its workers with "spawn": a script that calls run_batch needs
    the ``if __name__ == "__main__":`` guard (as for any multiprocessing pool)."""
    cpus = os.cpu_count() or 1
    workers = max(1, workers or cpus)
    if threads is None:
        threads = 0 if scheduler else max(1, cpus // workers)
    tasks = plan(script, files, outdir, args, threads, plugins)
    os.makedirs(os.path.abspath(outdir), exist_ok=True)
    summary = Summary(os.path.abspath(script), os.path.abspath(outdir), scheduler or f"local:{workers}")
    todo = []
    for task in tasks:
        manifest = None if force else is_complete(task)
        if manifest is None:
            todo.append(task)
        else:
            summary.add({"file": task.input_path, "output_dir": task.output_dir, "status": "skipped",
                         "outputs": list(manifest["outputs"]), "result": manifest.get("result"), "error": None,
                         "seconds": 0.0, "worker": None})
    start = time.perf_counter()
    with _progress(len(tasks), progress) as bar:
        bar.update(len(tasks) - len(todo))

        def done(record: dict) -> None:
            summary.add(record)
            bar.update(1)
            if record["status"] == "error":
                bar.write(f"{os.path.basename(record['file'])}: {record['error']}", file=sys.stderr)

        if todo:
            todo = largest_first(todo)
            if scheduler:
                _run_dask(todo, scheduler, done)
            else:
                _run_local(todo, workers, done)
    summary.wall_seconds = time.perf_counter() - start
    summary.write()
    return summary

"""One file of a batch: run the script on it in a fresh scene, publish its outputs atomically.

A task is plain data (picklable by value) and :func:`run_task` a module-level
function, so the local process pool and Dask workers run the same code.

The script sees ``scene`` (a fresh Scene), ``of``, ``argv`` (``[input, *args]``),
``input_path`` and ``output_dir``; it writes its files into ``output_dir`` and
may set ``result`` to a JSON-serializable value for the summary. The outputs
go to a hidden staging folder next to the final one, which becomes
``OUTDIR/<name>/`` by a rename only once the script succeeded and the
manifest (``_batch.json``: input size and time, script hash, output sizes,
result) is written. A folder with a manifest whose facts still hold is
complete; a rerun skips it.
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import socket
import tempfile
import time
import traceback
from dataclasses import dataclass, field

MANIFEST = "_batch.json"
_TRACEBACK_LINES = 12


@dataclass(frozen=True)
class BatchTask:
    script_path: str             # for tracebacks and the summary
    script_source: str
    input_path: str              # absolute
    output_dir: str              # the final folder, absolute
    args: tuple[str, ...] = ()
    threads: int = 0             # cap on the kernels' threads (0: no cap)
    plugins: frozenset[str] | None = field(default=None)  # None: every plug-in

    @property
    def fingerprint(self) -> dict:
        """What makes earlier outputs of this task still valid."""
        st = os.stat(self.input_path)
        script = hashlib.sha256(self.script_source.encode("utf-8")).hexdigest()
        return {"input": self.input_path, "input_size": st.st_size, "input_mtime_ns": st.st_mtime_ns,
                "script_sha256": script, "args": list(self.args)}


def is_complete(task: BatchTask) -> dict | None:
    """The manifest of task's earlier outputs if they are complete and current, else None."""
    try:
        with open(os.path.join(task.output_dir, MANIFEST), encoding="utf-8") as f:
            manifest = json.load(f)
        expected = task.fingerprint
    except (OSError, ValueError):
        return None
    if not isinstance(manifest, dict) or any(manifest.get(k) != v for k, v in expected.items()):
        return None
    outputs = manifest.get("outputs")
    if not isinstance(outputs, dict):
        return None
    for name, size in outputs.items():
        path = os.path.join(task.output_dir, name)
        if not os.path.isfile(path) or os.path.getsize(path) != size:
            return None
    return manifest


_configured = False


def _prepare_process(task: BatchTask):
    global _configured
    import openflipper as of

    if task.threads > 0 and of._core.thread_limit() != task.threads:
        of._core.set_thread_limit(task.threads)
    if not _configured:
        of.plugins.configure(only=None if task.plugins is None else set(task.plugins), batch_mode=True)
        _configured = True
    return of


def _outputs_of(folder: str) -> dict[str, int]:
    sizes = {}
    for root, _dirs, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            sizes[os.path.relpath(path, folder)] = os.path.getsize(path)
    return dict(sorted(sizes.items()))


def _publish(staging: str, final: str) -> None:
    """Replaces final by staging: the final name is always absent, the old or the new folder."""
    old = None
    if os.path.lexists(final):
        old = tempfile.mkdtemp(prefix=f".{os.path.basename(final)}.", suffix=".old", dir=os.path.dirname(final))
        os.rmdir(old)
        os.rename(final, old)
    os.rename(staging, final)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def run_task(task: BatchTask) -> dict:
    """Runs task; returns its summary record. Never raises for the script's own failures."""
    start = time.perf_counter()
    record = {"file": task.input_path, "output_dir": task.output_dir, "status": "error", "outputs": [],
              "result": None, "error": None, "seconds": 0.0, "worker": f"{socket.gethostname()}:{os.getpid()}"}
    staging = None
    try:
        of = _prepare_process(task)
        fingerprint = task.fingerprint
        parent = os.path.dirname(task.output_dir)
        os.makedirs(parent, exist_ok=True)
        staging = tempfile.mkdtemp(prefix=f".{os.path.basename(task.output_dir)}.", suffix=".partial", dir=parent)
        env = {"__name__": "__main__", "__file__": task.script_path, "scene": of.Scene(), "of": of,
               "argv": [task.input_path, *task.args], "input_path": task.input_path, "output_dir": staging,
               "result": None}
        try:
            exec(compile(task.script_source, task.script_path, "exec"), env)
        except SystemExit as exc:  # as `openflipper run`: exit 0 ends the script normally
            if exc.code not in (None, 0):
                raise RuntimeError(f"the script exited with {exc.code!r}") from None
        result = env.get("result")
        try:
            json.dumps(result)
        except (TypeError, ValueError) as exc:
            raise TypeError(f"the script's `result` is not JSON-serializable: {exc}") from None
        outputs = _outputs_of(staging)
        manifest = {**fingerprint, "outputs": outputs, "result": result}
        with open(os.path.join(staging, MANIFEST), "w", encoding="utf-8") as f:
            json.dump(manifest, f, indent=1)
            f.flush()
            os.fsync(f.fileno())
        _publish(staging, task.output_dir)
        staging = None
        record.update(status="ok", outputs=list(outputs), result=result)
    except Exception as exc:  # noqa: BLE001 - a failing file is reported, the others go on
        record["error"] = f"{type(exc).__name__}: {exc}"
        lines = traceback.format_exception(type(exc), exc, exc.__traceback__)
        record["traceback"] = "".join(lines[-_TRACEBACK_LINES:])
    finally:
        if staging is not None:
            shutil.rmtree(staging, ignore_errors=True)
        record["seconds"] = round(time.perf_counter() - start, 4)
    return record

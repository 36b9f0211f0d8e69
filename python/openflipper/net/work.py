"""Work distribution: ``scene.network.map(function, objects, **params)``.

    net = scene.network.start(role="both", bind=5899, keys=...)
    results = scene.network.map("smoother.smooth", meshes, iterations=5)
    [(r.object.name, r.instance, r.ok) for r in results]

The caller sends each object to a connected instance that accepts work
(``start(..., accept_work=True)`` or ``net.accept_work = True``; its hello
lists the "work" kind) and works on the rest itself. What travels is data,
never code or pickles:

- "work" (caller -> worker): the header names the job, the task, the
  registered function ("plugin.function") and the object's type; data frame 0
  is the registered-function call as the recorder writes it (JSON: typed
  arguments, the object as ``{"object": 1}``), frame 1 the object's array
  list and attributes (JSON: name, dtype, shape of each), the frames after it
  each array's raw bytes (checked: a plain numeric dtype, the size the shape
  says). The worker checks the function against its own
  registry and the arguments against its parameter specs (the replayer's
  checks, as for a peer's command) and runs it on a copy of the object in a
  scene of its own, which no peer sees.
- "work_result" (worker -> caller): ok or the refusal's reason, and the arrays
  the call changed (name, dtype, shape in the header, raw bytes in the data
  frames, checked the same way). The caller sets them on its object with
  ``set_array``: recorded commands, so its log replays them and they reach its
  synchronized peers like any local edit.

A worker checks who sends the work (accept_work, its filter) on the thread
that processes its events, then runs the task on a work thread of its own
(one task at a time, in arrival order; the C++ call releases the GIL), so
that thread (in the app the GUI thread) goes on processing events, commands
and repaints while a long task runs. The result is sent from the work
thread; ``stop()`` drops the tasks not yet begun.

A worker that disappears (bye, or silent past the heartbeat timeout, e.g.
killed) gets no more tasks and its pending objects are done locally, as are
those a worker refuses for a reason of its own (it does not accept work, a
function it does not have). An error of the function itself is the object's
result, not retried.
"""
from __future__ import annotations

import json
import logging
import math
import re
import time
import uuid
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from .. import _core
from ..plugin_manager import plugins as _plugins
from .messages import MessageError, _fields, _integer, _number, _text, register_kind
from .transport import Peer, log

_JOB = re.compile(r"^[0-9a-f]{32}$")
WORK_KINDS = ("work", "work_result")


def _check_job(body: dict) -> None:
    if not isinstance(body.get("job"), str) or not _JOB.match(body["job"]):
        raise MessageError("field 'job' must be 32 hex digits")
    _integer(body, "task", 0, 2**31 - 1)


def check_work(body: dict) -> None:
    _fields(body, {"job", "task", "function", "type"})
    _check_job(body)
    fn = _text(body, "function", 129)
    if fn.count(".") != 1 or not all(fn.split(".")):
        raise MessageError("field 'function' must be 'plugin.function'")
    _text(body, "type", 64)


DTYPES = ("bool", "int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64", "float32", "float64")
MAX_ARRAYS = 14   # MAX_BLOBS less the call and the array list


def check_arrays(arrays) -> None:
    if not isinstance(arrays, list) or len(arrays) > MAX_ARRAYS:
        raise MessageError(f"field 'arrays' must be a list of at most {MAX_ARRAYS} arrays")
    for a in arrays:
        if not isinstance(a, dict):
            raise MessageError("an array is {name, dtype, shape}")
        _fields(a, {"name", "dtype", "shape"})
        _text(a, "name", 64)
        if a["dtype"] not in DTYPES:
            raise MessageError(f"dtype {str(a['dtype'])[:20]!r} is not one of {', '.join(DTYPES)}")
        shape = a["shape"]
        if not isinstance(shape, list) or len(shape) > 4 or not all(
                isinstance(n, int) and not isinstance(n, bool) and 0 <= n < 2**40 for n in shape):
            raise MessageError("an array's shape is a list of at most 4 sizes")


def check_work_result(body: dict) -> None:
    _fields(body, {"job", "task", "ok"}, {"error", "seconds", "local_retry", "arrays"})
    if "arrays" in body:
        check_arrays(body["arrays"])
    _check_job(body)
    if not isinstance(body["ok"], bool):
        raise MessageError("field 'ok' must be true or false")
    if "error" in body:
        _text(body, "error", 1000)
    if "seconds" in body:
        _number(body, "seconds", 0.0)
    if "local_retry" in body and not isinstance(body["local_retry"], bool):
        raise MessageError("field 'local_retry' must be true or false")


register_kind("work", check_work)
register_kind("work_result", check_work_result)


@dataclass
class MapResult:
    """One object's outcome of ``scene.network.map``."""

    object: object          # the caller's object
    instance: str           # the name of the instance that did it ("local" for this one)
    ok: bool
    error: str = ""
    seconds: float = 0.0    # the work's time where it ran


# -- encoding objects ----------------------------------------------------------

def _encode_value(v):
    if isinstance(v, np.ndarray):
        return {"__array__": _core.encode_array_json(v)}
    if isinstance(v, dict):
        return {k: _encode_value(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_encode_value(x) for x in v]
    return v


def _decode_value(v):
    if isinstance(v, dict):
        if set(v) == {"__array__"}:
            return _core.decode_array_json(v["__array__"])
        return {k: _decode_value(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_decode_value(x) for x in v]
    return v


def raw_arrays(arrays: dict) -> tuple[list[dict], list[bytes]]:
    """({name, dtype, shape} per array, their little-endian bytes)."""
    meta, blobs = [], []
    for name, a in arrays.items():
        a = np.ascontiguousarray(a)
        if a.dtype.name not in DTYPES:
            raise ValueError(f"array {name} of dtype {a.dtype} does not travel raw")
        a = a.astype(a.dtype.newbyteorder("<"), copy=False)
        meta.append({"name": str(name), "dtype": a.dtype.name, "shape": list(a.shape)})
        blobs.append(a.tobytes())
    if len(meta) > MAX_ARRAYS:
        raise ValueError(f"an object of {len(meta)} arrays (at most {MAX_ARRAYS} travel)")
    return meta, blobs


def from_raw(meta: list[dict], blobs: list[bytes]) -> dict[str, np.ndarray]:
    """The arrays of raw_arrays, checked (the header was checked by check_arrays)."""
    check_arrays(meta)
    if len(meta) != len(blobs):
        raise ValueError(f"{len(meta)} arrays named, {len(blobs)} sent")
    out = {}
    for m, b in zip(meta, blobs):
        dtype = np.dtype(m["dtype"]).newbyteorder("<")
        count = math.prod(m["shape"])   # exact (no overflow)
        if count * dtype.itemsize != len(b):
            raise ValueError(f"array {m['name']}: {len(b)} bytes for shape {m['shape']} of {m['dtype']}")
        out[m["name"]] = np.frombuffer(b, dtype=dtype).reshape(m["shape"]).astype(dtype.newbyteorder("="))
    return out


def encode_object(obj) -> list[bytes]:
    """The work message's frames for an object: its array list and attributes (JSON), then each array's bytes."""
    e = _core._type_encode(obj)
    meta, blobs = raw_arrays(e["arrays"])
    head = json.dumps({"arrays": meta, "attributes": _encode_value(e["attributes"])}, allow_nan=False)
    return [head.encode("utf-8"), *blobs]


def decode_object(type_name: str, frames: list[bytes]):
    d = json.loads(bytes(frames[0]).decode("utf-8"))
    if not isinstance(d, dict) or set(d) != {"arrays", "attributes"}:
        raise ValueError("an object is {arrays, attributes}")
    try:
        arrays = from_raw(d["arrays"], [bytes(f) for f in frames[1:]])
    except MessageError as exc:
        raise ValueError(str(exc)) from None
    return _core.decode_object(type_name, arrays, _decode_value(d["attributes"])), arrays


def _spec(function: str) -> dict | None:
    plugin, _, name = function.partition(".")
    for f in _core.functions():
        if f["plugin"] == plugin and f["name"] == name:
            return f
    return None


def function_name(function) -> str:
    """'plugin.function' from that text, a (plugin, function) pair or ``scene.plugins.p.f``."""
    if isinstance(function, str):
        return function
    if isinstance(function, tuple) and len(function) == 2:
        return f"{function[0]}.{function[1]}"
    plugin = getattr(function, "_plugin", None) or getattr(function, "plugin", None)
    name = getattr(function, "_function", None) or getattr(function, "__name__", None)
    if isinstance(plugin, str) and isinstance(name, str):
        return f"{plugin}.{name}"
    raise TypeError(f"map takes a registered function as 'plugin.function', got {function!r}")


def call_text(function: str, params: dict) -> tuple[str, str]:
    """The call command's JSON for `function` on object 1 with `params`, and the object parameter's name.

    Raises ValueError for a function this instance does not have or parameters it has not."""
    _plugins.ensure_loaded()
    spec = _spec(function)
    if spec is None:
        raise ValueError(f"no registered function {function!r}")
    objects = [p["name"] for p in spec["params"] if p["type"] == "object"]
    if len(objects) != 1:
        raise ValueError(f"{function} takes {len(objects)} objects; map runs functions of one object")
    known = {p["name"] for p in spec["params"]}
    unknown = set(params) - known
    if unknown or objects[0] in params:
        raise ValueError(f"{function} has no parameter(s) {', '.join(sorted(unknown or {objects[0]}))} to give "
                         f"(parameters: {', '.join(p['name'] for p in spec['params'])})")
    plugin, _, name = function.partition(".")
    try:
        args = json.loads(json.dumps(params, allow_nan=False))
    except (TypeError, ValueError) as exc:
        raise ValueError(f"map's parameters travel as JSON (numbers, text, lists): {exc}") from None
    args[objects[0]] = {"object": 1}
    return json.dumps({"op": "call", "params": {"plugin": plugin, "function": name}, "args": args,
                       "created": [], "seq": 1}), objects[0]


def run_work(function: str, type_name: str, call: bytes, frames: list[bytes], scene_type) -> dict[str, np.ndarray]:
    """The worker's side: runs the call on a copy of the object in a scene of its own (a new
    scene_type(), the worker's Scene class); returns the arrays it changed. Raises ValueError
    for what it refuses."""
    _plugins.ensure_loaded()
    if _spec(function) is None:
        raise ValueError(f"no registered function {function!r} here")
    command = _core.Command.from_json(bytes(call).decode("utf-8"))
    if command.op != "call" or command.label != function:
        raise ValueError(f"the work's command is {command.op} {command.label}, not a call of {function}")
    obj, before = decode_object(type_name, frames)
    scratch = scene_type()
    local = scratch.add(obj)
    replayer = _core._Replayer(scratch)
    replayer.bind(1, local.id)
    replayer.run(command)  # checks the arguments against the function's specs
    changed = {}
    for name, a in _core._type_encode(local)["arrays"].items():
        a, b = np.asarray(a), before.get(name)
        if b is None or b.shape != a.shape or b.dtype != a.dtype or not np.array_equal(a, b, equal_nan=True):
            changed[name] = a
    return changed


class WorkSync:
    """The work kinds of one Network: serving work (accept_work) and map's bookkeeping."""

    def __init__(self, net):
        self.net = net
        self.accept_work = False
        self.served = 0             # tasks this instance did for peers
        self.reassigned = 0         # tasks of map taken back from a worker that disappeared or declined
        self._jobs: dict[str, dict] = {}
        self._runner: ThreadPoolExecutor | None = None   # the work thread, started by the first task

    # -- worker ---------------------------------------------------------------
    def serve(self, peer: Peer, msg) -> None:
        """A peer's work message: declined here, or run on the work thread (see the module doc)."""
        transport = self.net.transport
        if not self.accept_work:
            return self._decline(transport, peer, msg, "this instance does not accept work")
        if not self.net._filter_of(peer).takes("work"):
            return self._decline(transport, peer, msg, "this instance's filter does not take work from you")
        if self._runner is None:
            self._runner = ThreadPoolExecutor(max_workers=1, thread_name_prefix="openflipper-net-work")
        self._runner.submit(self._run, transport, peer, msg)

    def _decline(self, transport, peer: Peer, msg, why: str) -> None:
        log(logging.INFO, f"work from {peer.name} declined: {why}")
        transport.send([peer.link], "work_result", {"job": msg.body["job"], "task": msg.body["task"], "ok": False,
                                                    "error": why[:1000], "local_retry": True})

    def _run(self, transport, peer: Peer, msg) -> None:
        """On the work thread: runs the task and sends its result."""
        body = msg.body
        reply = {"job": body["job"], "task": body["task"]}
        t0 = time.perf_counter()
        try:
            if len(msg.blobs) < 2:
                raise ValueError(f"a work message carries at least 2 data frames, this one {len(msg.blobs)}")
            try:
                _plugins.ensure_loaded()
            except Exception:
                pass
            if _spec(body["function"]) is None:
                raise _Decline(f"no registered function {body['function']!r} here")
            changed = run_work(body["function"], body["type"], msg.blobs[0], msg.blobs[1:], type(self.net.scene))
            meta, blobs = raw_arrays(changed)
        except _Decline as exc:
            return self._decline(transport, peer, msg, str(exc))
        except Exception as exc:
            log(logging.WARNING, f"work from {peer.name} ({body['function']}) failed: {type(exc).__name__}: {exc}")
            transport.send([peer.link], "work_result", {**reply, "ok": False,
                                                        "error": f"{type(exc).__name__}: {exc}"[:1000],
                                                        "seconds": time.perf_counter() - t0})
            return
        self.served += 1
        transport.send([peer.link], "work_result",
                       {**reply, "ok": True, "seconds": time.perf_counter() - t0, "arrays": meta}, blobs)

    def close(self) -> None:
        """Drops the tasks not yet begun; one running ends on its own (its result goes nowhere)."""
        if self._runner is not None:
            self._runner.shutdown(wait=False, cancel_futures=True)
            self._runner = None

    # -- caller ---------------------------------------------------------------
    def result(self, peer: Peer, msg) -> None:
        job = self._jobs.get(msg.body["job"])
        if job is None:
            return  # a job that is over (its task was done locally meanwhile)
        job["results"].append((peer, msg))

    def workers(self) -> dict[str, Peer]:
        out: dict[str, Peer] = {}
        for p in sorted(self.net.transport.peers(), key=lambda p: p.direction != "out"):
            if p.ready and "work" in p.accepts and p.instance not in out and self.net._filter_of(p).sends("work"):
                out[p.instance] = p
        return out

    def map(self, function, objects, *, local: bool = True, window: int = 2, timeout: float | None = None,
            **params) -> list[MapResult]:
        net = self.net
        fn = function_name(function)
        objects = list(objects)
        call, _ = call_text(fn, params)
        call_b = call.encode("utf-8")
        job_id = uuid.uuid4().hex
        results: list[MapResult | None] = [None] * len(objects)
        queue = deque(range(len(objects)))
        pending: dict[int, tuple[str, str, float]] = {}      # task -> (worker instance, name, sent at)
        given: dict[str, int] = {}                            # worker instance -> tasks outstanding
        excluded: set[str] = set()
        job = self._jobs[job_id] = {"results": []}
        deadline = None if timeout is None else time.monotonic() + timeout
        encoded: dict[int, bytes] = {}
        try:
            while queue or pending:
                workers = {i: p for i, p in self.workers().items() if i not in excluded}
                # Peers that went away: their tasks go back to the queue (done locally if nobody else takes them).
                for task, (inst, name, _) in list(pending.items()):
                    if inst not in workers:
                        log(logging.INFO, f"map: {name} is gone; object {task} goes back to the queue")
                        del pending[task]
                        given.pop(inst, None)
                        excluded.add(inst)
                        self.reassigned += 1
                        queue.appendleft(task)
                # Hand out tasks.
                for inst, p in workers.items():
                    while queue and given.get(inst, 0) < window:
                        task = queue.popleft()
                        if task not in encoded:
                            encoded[task] = encode_object(objects[task])
                        body = {"job": job_id, "task": task, "function": fn, "type": objects[task].type_name}
                        net.transport.send([p.link], "work", body, [call_b, *encoded[task]])
                        pending[task] = (inst, p.name, time.monotonic())
                        given[inst] = given.get(inst, 0) + 1
                # Results that arrived.
                net.process_events(timeout=0.0 if (local and queue) else 0.005)
                while job["results"]:
                    peer, msg = job["results"].pop(0)
                    task = msg.body["task"]
                    entry = pending.get(task)
                    if entry is None or entry[0] != peer.instance:
                        continue
                    del pending[task]
                    given[peer.instance] -= 1
                    if not msg.body["ok"] and msg.body.get("local_retry"):
                        excluded.add(peer.instance)
                        self.reassigned += 1
                        log(logging.INFO, f"map: {peer.name} declined object {task}: {msg.body.get('error', '')}")
                        queue.appendleft(task)
                        continue
                    results[task] = self._apply_result(peer, objects[task], msg)
                # Local work while workers are busy (or when there are none).
                if queue and (local or not workers):
                    if not workers or local:
                        task = queue.pop()
                        results[task] = self._local(fn, objects[task], params)
                if deadline is not None and time.monotonic() > deadline:
                    for task in list(pending):
                        queue.append(task)
                        del pending[task]
                    while queue:
                        task = queue.pop()
                        results[task] = self._local(fn, objects[task], params)
        finally:
            self._jobs.pop(job_id, None)
        return results  # type: ignore[return-value]

    def _apply_result(self, peer: Peer, obj, msg) -> MapResult:
        seconds = float(msg.body.get("seconds", 0.0))
        if not msg.body["ok"]:
            return MapResult(obj, peer.name, False, msg.body.get("error", ""), seconds)
        try:
            arrays = from_raw(msg.body.get("arrays", []), msg.blobs)
            for name, a in arrays.items():
                obj.set_array(name, a)   # recorded here: the log replays it, the peers get it
        except Exception as exc:
            log(logging.WARNING, f"work result from {peer.name} refused: {type(exc).__name__}: {exc}")
            return MapResult(obj, peer.name, False, f"result refused: {exc}", seconds)
        return MapResult(obj, peer.name, True, "", seconds)

    def _local(self, fn: str, obj, params: dict) -> MapResult:
        plugin, _, name = fn.partition(".")
        t0 = time.perf_counter()
        try:
            getattr(getattr(self.net.scene.plugins, plugin), name)(obj, **params)
        except Exception as exc:
            return MapResult(obj, "local", False, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
        return MapResult(obj, "local", True, "", time.perf_counter() - t0)


class _Decline(Exception):
    """A worker's refusal that the caller answers by doing the object itself."""


def map_locally(scene, function, objects, **params) -> list[MapResult]:
    """map without a network: every object here."""
    fn = function_name(function)
    call_text(fn, params)  # the same checks
    plugin, _, name = fn.partition(".")
    out = []
    for obj in objects:
        t0 = time.perf_counter()
        try:
            getattr(getattr(scene.plugins, plugin), name)(obj, **params)
            out.append(MapResult(obj, "local", True, "", time.perf_counter() - t0))
        except Exception as exc:
            out.append(MapResult(obj, "local", False, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0))
    return out

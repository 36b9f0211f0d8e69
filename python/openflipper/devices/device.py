"""InputDevice: the plug-in interface of input devices.

A device kind derives from :class:`InputDevice` and fills three hooks, which
run on the device's own thread:

    connect()        open the port / socket; raise DeviceUnavailable (or OSError) if it is not there
    read(timeout)    wait at most `timeout` s, return the DeviceEvents that arrived
                     (raise DeviceLost or OSError when the device went away)
    disconnect()     release it

The base class runs the thread: it connects (retrying every
``retry_interval`` s until the device appears), reads, reconnects after an
unplug, runs the preprocessing filters, and forwards every event to its
listeners, to the scenes it is attached to (the event bus, as "DeviceEvent")
and to a bounded queue for :meth:`events`. Nothing a device sends stops the
thread: bad data is counted (``counters``) and skipped.

    with of.devices.open("serial", "/dev/ttyUSB0", filters=[Smooth(0.03)]) as dev:
        dev.attach(scene)              # scene.subscribe("DeviceEvent", ...) sees its events
        for event in dev.events(timeout=5):
            ...
"""
from __future__ import annotations

import collections
import logging
import threading
import time
import weakref
from dataclasses import dataclass
from typing import Callable, ClassVar, Iterable, Iterator, Sequence

from .. import _core
from .events import DeviceEvent
from .filters import Filter, filter_from_dict
from .stream_recorder import Recorder

_started: "weakref.WeakSet[InputDevice]" = weakref.WeakSet()  # opened in this process (registry.open_devices)
_started_lock = threading.Lock()

_log = logging.getLogger("openflipper.devices")


class DeviceError(RuntimeError):
    """A device cannot be used (bad address, missing library, ...)."""


class DeviceUnavailable(DeviceError):
    """The device is not there (yet); the device thread retries."""


class DeviceLost(DeviceError):
    """The device went away while open (unplugged, daemon stopped); the thread reconnects."""


@dataclass(frozen=True)
class DeviceInfo:
    """A device that discovery found: open it with ``of.devices.open(kind, address)``."""

    kind: str
    address: str
    name: str = ""
    detail: str = ""


class InputDevice:
    """Base class of device kinds; see the module docstring for the hooks."""

    kind: ClassVar[str] = ""
    description: ClassVar[str] = ""

    def __init__(self, address: str = "", *, name: str = "", filters: Sequence[Filter | dict] = (),
                 reconnect: bool = True, retry_interval: float = 0.5, queue_size: int = 10000):
        self.address = str(address)
        self.name = name or (f"{self.kind}:{self.address}" if self.address else self.kind)
        self.filters: list[Filter] = [filter_from_dict(f) if isinstance(f, dict) else f for f in filters]
        self.reconnect = bool(reconnect)
        self.retry_interval = float(retry_interval)
        self._queue: collections.deque[DeviceEvent] = collections.deque()
        self._queue_size = int(queue_size)
        self._queue_cv = threading.Condition()
        self._listeners: list[Callable[[DeviceEvent], None]] = []
        self._scenes: list = []
        self._lock = threading.Lock()
        self._counters: collections.Counter = collections.Counter()
        self._state = "closed"
        self._last_error = ""
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._state_cv = threading.Condition()

    # -- hooks for device kinds -------------------------------------------
    def connect(self) -> None:
        """Opens the device; raise DeviceUnavailable or OSError while it is not there."""

    def read(self, timeout: float) -> Iterable[DeviceEvent]:
        """Waits at most timeout seconds; returns the events that arrived."""
        raise NotImplementedError

    def disconnect(self) -> None:
        """Releases what connect() opened (called after every connection, also a lost one)."""

    @classmethod
    def discover(cls) -> list[DeviceInfo]:
        """Devices of this kind on this machine (may be empty)."""
        return []

    @classmethod
    def available(cls) -> tuple[bool, str]:
        """(True, "") when this kind can run here, else (False, the reason)."""
        return True, ""

    # -- lifecycle ----------------------------------------------------------
    def open(self, wait: float | None = None) -> "InputDevice":
        """Starts the device thread; with ``wait`` seconds, waits until connected
        (DeviceUnavailable if it did not connect in time; the thread keeps trying)."""
        ok, reason = self.available()
        if not ok:
            raise DeviceError(f"{self.name}: the {self.kind} device kind cannot run here: {reason}")
        if self._thread is None or not self._thread.is_alive():
            self._stop.clear()
            self._set_state("connecting")
            self._thread = threading.Thread(target=self._run, name=f"openflipper device {self.name}", daemon=True)
            self._thread.start()
            with _started_lock:
                _started.add(self)
        if wait is not None and not self.wait_state("open", wait):
            raise DeviceUnavailable(f"{self.name}: not connected after {wait} s ({self._last_error or 'no answer'})")
        return self

    def close(self, timeout: float = 5.0) -> None:
        """Stops the thread and disconnects; events already queued stay readable."""
        self._stop.set()
        t = self._thread
        if t is not None and t is not threading.current_thread():
            t.join(timeout)
            if t.is_alive():
                _log.warning("%s: the device thread did not stop within %s s", self.name, timeout)
        self._thread = None
        self._set_state("closed")
        with self._queue_cv:
            self._queue_cv.notify_all()

    def __enter__(self) -> "InputDevice":
        return self.open() if self._thread is None else self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def state(self) -> str:
        """"closed", "connecting" (waiting for the device), "open" or "lost" (reconnecting)."""
        return self._state

    @property
    def last_error(self) -> str:
        return self._last_error

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def wait_state(self, state: str, timeout: float) -> bool:
        """Waits until the device is in `state`; False on timeout."""
        with self._state_cv:
            return self._state_cv.wait_for(lambda: self._state == state, timeout)

    def _set_state(self, state: str) -> None:
        with self._state_cv:
            self._state = state
            self._state_cv.notify_all()

    # -- counters -----------------------------------------------------------
    def count(self, what: str, n: int = 1) -> None:
        """Adds to a counter (device kinds count what they skip: "garbage", "checksum", ...)."""
        with self._lock:
            self._counters[what] += n

    @property
    def counters(self) -> dict[str, int]:
        """events, dropped (queue full), connects, disconnects, errors, and the kind's own."""
        with self._lock:
            return dict(self._counters)

    def record(self, path):
        """Starts recording this device's (filtered) events to a file; returns the Recorder (stop() it)."""
        return Recorder(self, path)

    def info(self) -> dict:
        return {"name": self.name, "kind": self.kind, "address": self.address, "state": self.state,
                "last_error": self.last_error, "counters": self.counters}

    # -- the stream ---------------------------------------------------------
    def add_listener(self, fn: Callable[[DeviceEvent], None]) -> Callable[[], None]:
        """Calls fn(event) on the device thread for each event; returns a function that removes it."""
        with self._lock:
            self._listeners.append(fn)

        def remove() -> None:
            with self._lock:
                if fn in self._listeners:
                    self._listeners.remove(fn)

        return remove

    def attach(self, scene) -> "InputDevice":
        """Posts each event to the scene's event bus as "DeviceEvent" (delivered by
        ``scene.process_events()`` or the app's event loop)."""
        with self._lock:
            if scene not in self._scenes:
                self._scenes.append(scene)
        return self

    def detach(self, scene) -> None:
        with self._lock:
            if scene in self._scenes:
                self._scenes.remove(scene)

    def get(self, timeout: float | None = None) -> DeviceEvent | None:
        """The next queued event, waiting at most timeout seconds (None: no event)."""
        with self._queue_cv:
            if not self._queue_cv.wait_for(lambda: self._queue or self._stop.is_set(), timeout):
                return None
            return self._queue.popleft() if self._queue else None

    def events(self, timeout: float | None = None) -> Iterator[DeviceEvent]:
        """Yields queued events until none arrives for `timeout` seconds or the device closes."""
        while True:
            e = self.get(timeout)
            if e is None:
                return
            yield e

    def drain(self) -> list[DeviceEvent]:
        """Every event queued so far, without waiting."""
        with self._queue_cv:
            out = list(self._queue)
            self._queue.clear()
            return out

    def emit(self, event: DeviceEvent) -> None:
        """Filters and forwards one event (a Python driver may call it from any thread)."""
        self.emit_many((event,))

    def emit_many(self, events: Iterable[DeviceEvent]) -> None:
        """Filters and forwards events in order: queue, listeners, the attached scenes' buses."""
        kept = []
        for event in events:
            if not event.device or not event.received:
                event = event.with_(device=event.device or self.name, received=event.received or time.monotonic())
            for f in self.filters:
                try:
                    event = f(event)
                except Exception as exc:  # a filter's bug must not stop the stream
                    self.count("filter_errors")
                    self._last_error = f"filter {getattr(f, 'name', f)!r}: {exc}"
                    event = None
                if event is None:
                    break
            if event is not None:
                kept.append(event)
        if not kept:
            return
        with self._lock:
            self._counters["events"] += len(kept)
            listeners, scenes = list(self._listeners), list(self._scenes)
        with self._queue_cv:
            dropped = max(0, len(self._queue) + len(kept) - self._queue_size)
            for _ in range(min(dropped, len(self._queue))):
                self._queue.popleft()
            self._queue.extend(kept[-self._queue_size:])
            self._queue_cv.notify_all()
        if dropped:
            self.count("dropped", dropped)
        for event in kept:
            for fn in listeners:
                try:
                    fn(event)
                except Exception as exc:
                    self.count("listener_errors")
                    _log.error("%s: a listener failed: %s", self.name, exc)
            for scene in scenes:
                _core.post_device_event(scene, event)  # C++ subscribers read it as of::DeviceEvent

    # -- the thread ---------------------------------------------------------
    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                self.connect()
            except (DeviceUnavailable, OSError) as exc:
                self._last_error = str(exc)
                self._stop.wait(self.retry_interval)
                continue
            except Exception as exc:
                self.count("errors")
                self._last_error = f"{type(exc).__name__}: {exc}"
                _log.error("%s: connecting failed: %s", self.name, self._last_error)
                self._stop.wait(self.retry_interval)
                continue
            self.count("connects")
            self._set_state("open")
            try:
                while not self._stop.is_set():
                    events = self.read(0.1)
                    if events:
                        self.emit_many(events)
            except (DeviceLost, OSError) as exc:
                self.count("disconnects")
                self._last_error = str(exc)
                _log.warning("%s: lost (%s)%s", self.name, exc, "; reconnecting" if self.reconnect else "")
            except Exception as exc:  # a bug in a device kind: logged, then the device starts over
                self.count("errors")
                self._last_error = f"{type(exc).__name__}: {exc}"
                _log.error("%s: device thread error: %s", self.name, self._last_error)
            finally:
                try:
                    self.disconnect()
                except Exception as exc:
                    _log.warning("%s: disconnect failed: %s", self.name, exc)
            if self._stop.is_set():
                break
            if not self.reconnect:
                self._set_state("closed")
                return
            self._set_state("lost")
            self._stop.wait(self.retry_interval)
        self._set_state("closed")

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name!r} {self.state}>"


class VirtualDevice(InputDevice):
    """A device fed from Python (``push``), e.g. by a driver with its own thread or a test."""

    kind = "virtual"
    description = "events pushed from Python (push(event))"

    def __init__(self, address: str = "", **kwargs):
        super().__init__(address, **kwargs)
        self._pending: collections.deque[DeviceEvent] = collections.deque()
        self._wake = threading.Event()

    def push(self, event: DeviceEvent) -> None:
        """Queues an event for the device thread (thread-safe). The push is the event's
        arrival, so ``received`` is stamped here, not when the device thread wakes."""
        self._pending.append(event if event.received else event.with_(received=time.monotonic()))
        self._wake.set()

    def read(self, timeout: float) -> list[DeviceEvent]:
        if not self._pending:
            self._wake.wait(timeout)
        self._wake.clear()
        out = []
        while self._pending:
            out.append(self._pending.popleft())
        return out


def started_devices() -> list[InputDevice]:
    """The devices opened in this process that are still alive (closed ones included)."""
    with _started_lock:
        return list(_started)

"""Writing a device's stream to a recording file as it arrives (the format: recording.py)."""
from __future__ import annotations

import json
import os
import threading
from pathlib import Path

from .events import DeviceEvent

FORMAT = "openflipper-device-recording"


class Recorder:
    """Writes a device's events to a file as they arrive; ``stop()`` completes the file
    (written to ``<path>.part`` and renamed, so a reader never sees half a recording)."""

    def __init__(self, device, path: str | os.PathLike):
        self.path = Path(path)
        self._part = self.path.with_name(self.path.name + ".part")
        self._file = open(self._part, "w", encoding="utf-8")  # noqa: SIM115 - closed in stop()
        self._file.write(json.dumps({"format": FORMAT, "version": 1, "device": device.name, "kind": device.kind,
                                     "address": device.address}) + "\n")
        self._start: float | None = None
        self._lock = threading.Lock()
        self.count = 0
        self._remove = device.add_listener(self._write)

    def _write(self, e: DeviceEvent) -> None:
        with self._lock:
            if self._file is None:
                return
            if self._start is None:
                self._start = e.received
            self._file.write(json.dumps({"at": round(e.received - self._start, 6), **e.to_dict()}) + "\n")
            self.count += 1

    def stop(self) -> Path:
        """Stops recording; returns the file's path."""
        self._remove()
        with self._lock:
            if self._file is not None:
                self._file.flush()
                os.fsync(self._file.fileno())
                self._file.close()
                self._file = None
                os.replace(self._part, self.path)
        return self.path

    def __enter__(self) -> "Recorder":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

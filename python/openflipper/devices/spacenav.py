"""SpaceNavigator and other 3Dconnexion devices (kind "spacenav"), through libspnav.

libspnav (Debian: libspnav0 / libspnav-dev) speaks the spacenavd protocol
over the daemon's UNIX socket; the address is that socket's path (empty:
libspnav's own choice, ``$SPNAV_SOCKET``, ``/etc/spnavrc`` or
``/var/run/spnav.sock``). Motion comes as one "motion" event per report:
translation and rotation, each divided by ``full_scale`` (the device's
deflection at the stops, about 350 for a SpaceNavigator) and clamped to
[-1, 1], in the view's frame (x right, y up, z towards the viewer;
spacenavd's z points into the screen and is negated). Buttons are "button"
events. The daemon has no clock: ``time`` is the host's monotonic clock.
libspnav keeps one connection per process, so one spacenav device at a time.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import select
import socket
import threading
import time

from .device import DeviceInfo, DeviceLost, DeviceUnavailable, InputDevice
from .events import DeviceEvent
from .registry import register_kind

_EVENT_MOTION, _EVENT_BUTTON = 1, 2
_EVMASK_MOTION, _EVMASK_BUTTON = 0x01, 0x02
_DEFAULT_SOCKET = "/var/run/spnav.sock"


class _Motion(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("x", ctypes.c_int), ("y", ctypes.c_int), ("z", ctypes.c_int),
                ("rx", ctypes.c_int), ("ry", ctypes.c_int), ("rz", ctypes.c_int), ("period", ctypes.c_uint),
                ("data", ctypes.POINTER(ctypes.c_int))]


class _Button(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("press", ctypes.c_int), ("bnum", ctypes.c_int)]


class _Event(ctypes.Union):  # spnav_event
    _fields_ = [("type", ctypes.c_int), ("motion", _Motion), ("button", _Button), ("_space", ctypes.c_int * 16)]


_lib = None
_lib_error = ""
_in_use = threading.Lock()  # libspnav: one connection per process


def _library():
    global _lib, _lib_error
    if _lib is None and not _lib_error:
        name = ctypes.util.find_library("spnav") or "libspnav.so.0"
        try:
            lib = ctypes.CDLL(name)
        except OSError as exc:
            _lib_error = f"libspnav is not installed (Debian: libspnav0): {exc}"
            return None
        lib.spnav_poll_event.argtypes = [ctypes.POINTER(_Event)]
        lib.spnav_client_name.argtypes = [ctypes.c_char_p]
        lib.spnav_evmask.argtypes = [ctypes.c_uint]
        _lib = lib
    return _lib


@register_kind
class SpaceNavigator(InputDevice):
    """A 3Dconnexion device through spacenavd and libspnav (address: the daemon's socket)."""

    kind = "spacenav"
    description = "SpaceNavigator and other 3Dconnexion devices through spacenavd (libspnav)"

    def __init__(self, address: str = "", *, full_scale: float = 350.0, **kwargs):
        super().__init__(address, **kwargs)
        if not full_scale > 0:
            raise ValueError(f"spacenav: full_scale must be > 0, got {full_scale}")
        self.full_scale = float(full_scale)
        self._lib = None
        self._sock: socket.socket | None = None
        self._holds = False
        self.protocol = -1

    @classmethod
    def available(cls) -> tuple[bool, str]:
        return (_library() is not None, _lib_error)

    @classmethod
    def discover(cls) -> list[DeviceInfo]:
        path = os.environ.get("SPNAV_SOCKET") or _DEFAULT_SOCKET
        return [DeviceInfo(cls.kind, path, "spacenavd", "daemon socket")] if os.path.exists(path) else []

    def connect(self) -> None:
        lib = _library()
        if not _in_use.acquire(blocking=False):
            raise DeviceUnavailable(f"{self.name}: libspnav holds one connection per process and another spacenav device has it")
        self._holds = True
        try:
            saved = os.environ.get("SPNAV_SOCKET")
            if self.address:
                os.environ["SPNAV_SOCKET"] = self.address  # libspnav reads it in spnav_open
            try:
                opened = lib.spnav_open()
            finally:
                if self.address:
                    if saved is None:
                        os.environ.pop("SPNAV_SOCKET", None)
                    else:
                        os.environ["SPNAV_SOCKET"] = saved
            if opened == -1:
                raise DeviceUnavailable(f"{self.name}: no spacenavd at {self.address or 'the default socket'}")
            self._lib = lib
            self.protocol = lib.spnav_protocol()
            if self.protocol >= 1:
                lib.spnav_client_name(b"openflipper")
                lib.spnav_evmask(_EVMASK_MOTION | _EVMASK_BUTTON)
            # A second handle on the daemon's socket to tell an orderly close from "no event yet".
            self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM, fileno=os.dup(lib.spnav_fd()))
        except BaseException:
            self._release()
            raise

    def _release(self) -> None:
        if self._sock is not None:
            self._sock.close()
            self._sock = None
        if self._lib is not None:
            self._lib.spnav_close()
            self._lib = None
        if self._holds:
            self._holds = False
            _in_use.release()

    def disconnect(self) -> None:
        self._release()

    def read(self, timeout: float) -> list[DeviceEvent]:
        ready, _, _ = select.select([self._sock], [], [], timeout)
        if not ready:
            return []
        try:
            if not self._sock.recv(1, socket.MSG_PEEK | socket.MSG_DONTWAIT):
                raise DeviceLost(f"{self.name}: spacenavd closed the connection")
        except BlockingIOError:
            return []
        out, ev = [], _Event()
        while self._lib.spnav_poll_event(ctypes.byref(ev)):
            now = time.monotonic()
            if ev.type == _EVENT_MOTION:
                m, s = ev.motion, self.full_scale
                clamp = lambda v: max(-1.0, min(1.0, v / s))  # noqa: E731
                out.append(DeviceEvent("motion", now, self.name, 0, position=(clamp(m.x), clamp(m.y), -clamp(m.z)),
                                       orientation=(clamp(m.rx), clamp(m.ry), -clamp(m.rz)), received=now))
            elif ev.type == _EVENT_BUTTON:
                out.append(DeviceEvent("button", now, self.name, ev.button.bnum, value=1.0 if ev.button.press else 0.0,
                                       received=now))
            else:
                self.count("other")
        return out

"""The SpaceNavigator device through the real libspnav, against a fake
spacenavd on a UNIX socket that this test starts: it answers libspnav's
protocol handshake and requests as spacenavd does (protocol 1, 32-byte
packets) and sends motion and button events; then it goes away and comes back."""
from __future__ import annotations

import socket
import struct
import threading

import pytest

import openflipper as of
from waiting import wait_for

REQ_TAG, REQ_CHANGE_PROTO, REQ_SET_NAME, REQ_SET_EVMASK = 0x7FAA0000, 0x5500, 0x1000, 0x1003
UEV_MOTION, UEV_PRESS, UEV_RELEASE = 0, 1, 2


class FakeSpacenavd:
    """One client at a time; `send_*` queue events for the connected client."""

    def __init__(self, path):
        self.path = str(path)
        self.server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.server.bind(self.path)
        self.server.listen(1)
        self.server.settimeout(0.05)
        self.client = None
        self.requests, self.names, self.evmask = [], [], None
        self.ready = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _recv(self, n):
        data = b""
        while len(data) < n and not self._stop.is_set():
            try:
                chunk = self.client.recv(n - len(data))
            except socket.timeout:
                continue
            if not chunk:
                return None
            data += chunk
        return data

    def _run(self):
        while not self._stop.is_set():
            try:
                self.client, _ = self.server.accept()
            except socket.timeout:
                continue
            self.client.settimeout(0.05)
            hello = self._recv(4)
            if hello is None:
                continue
            (cmd,) = struct.unpack("<i", hello)
            assert cmd == REQ_TAG | REQ_CHANGE_PROTO | 1, hex(cmd)
            self.client.sendall(struct.pack("<i", REQ_TAG | REQ_CHANGE_PROTO | 1))   # we speak protocol 1
            while not self._stop.is_set():
                try:
                    self.client.settimeout(0.3)
                    packet = self._recv(32)
                except OSError:
                    break
                if packet is None:
                    break
                req, *data = struct.unpack("<8i", packet)
                self.requests.append(req & 0xFFFF)
                if req & 0xFFFF == REQ_SET_NAME:
                    self.names.append(struct.pack("<6i", *data[:6]).split(b"\0")[0])   # no answer, as spacenavd
                elif req & 0xFFFF == REQ_SET_EVMASK:
                    self.evmask = data[0]
                    self.client.sendall(struct.pack("<8i", req, data[0], 0, 0, 0, 0, 0, 0))
                    self.ready.set()

    def send(self, *ints):
        self.client.sendall(struct.pack("<8i", *ints, *([0] * (8 - len(ints)))))

    def motion(self, x, y, z, rx, ry, rz, period=16):
        self.send(UEV_MOTION, x, y, z, rx, ry, rz, period)

    def button(self, number, pressed):
        self.send(UEV_PRESS if pressed else UEV_RELEASE, number)

    def drop_client(self):
        self.ready.clear()
        self.client.close()

    def close(self):
        self._stop.set()
        self._thread.join(5)
        if self.client:
            self.client.close()
        self.server.close()


@pytest.fixture
def daemon(tmp_path):
    d = FakeSpacenavd(tmp_path / "spnav.sock")
    yield d
    d.close()


def test_libspnav_is_available():
    ok, reason = of.devices.SpaceNavigator.available()
    assert ok, reason   # Debian: libspnav0 (scripts/install_deps.sh installs libspnav-dev)


def test_motion_and_buttons_from_spacenavd(daemon):
    with of.devices.open("spacenav", daemon.path, name="sn", full_scale=350, wait=5) as dev:
        assert daemon.ready.wait(5) and dev.protocol == 1
        assert daemon.evmask == 0x03 and b"openflip" in b"".join(daemon.names)
        daemon.motion(175, -350, 70, 0, 35, -700)
        daemon.button(1, True)
        daemon.button(1, False)
        got = [dev.get(5) for _ in range(3)]
    m, press, release = got
    assert m.kind == "motion" and m.device == "sn"
    assert m.position == pytest.approx((0.5, -1.0, -0.2))          # z: spacenavd's into the screen -> towards the viewer
    assert m.orientation == pytest.approx((0.0, 0.1, 1.0))         # clamped at full scale, z negated
    assert (press.kind, press.id, press.pressed) == ("button", 1, True)
    assert (release.id, release.pressed) == (1, False)
    assert m.received <= press.received <= release.received


def test_the_daemon_going_away_is_reconnected(daemon):
    dev = of.devices.open("spacenav", daemon.path, retry_interval=0.05, wait=5)
    try:
        assert daemon.ready.wait(5)
        daemon.motion(1, 2, 3, 4, 5, 6)
        assert dev.get(5) is not None
        daemon.drop_client()
        assert wait_for(lambda: dev.counters.get("disconnects", 0) >= 1)
        assert dev.counters.get("disconnects") == 1
        assert daemon.ready.wait(5) and dev.wait_state("open", 5)
        daemon.button(3, True)
        e = dev.get(5)
        assert e is not None and e.id == 3 and dev.counters["connects"] == 2
    finally:
        dev.close()


def test_no_daemon_is_retried_and_one_connection_per_process(tmp_path, daemon):
    lonely = of.devices.open("spacenav", str(tmp_path / "none.sock"), retry_interval=0.02)
    try:
        assert wait_for(lambda: "no spacenavd" in (lonely.last_error or ""))
        assert lonely.state == "connecting"
    finally:
        lonely.close()
    with of.devices.open("spacenav", daemon.path, wait=5):
        second = of.devices.open("spacenav", daemon.path, retry_interval=0.02)
        try:
            assert wait_for(lambda: "one connection per process" in (second.last_error or ""))
            assert second.state == "connecting"
        finally:
            second.close()

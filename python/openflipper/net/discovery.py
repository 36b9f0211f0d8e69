"""Discovery: instances announce themselves by UDP beacons and list the beacons they hear.

A beacon is one small JSON datagram, sent every `interval_s`:

    {"app": "openflipper", "v": 1, "name": "...", "instance": "<32 hex>", "port": 5899,
     "fingerprint": "<16 hex>"}

By default beacons go to the loopback broadcast address 127.255.255.255
(other instances on this machine) and listeners hear only that, as
instances listen on 127.0.0.1 unless told otherwise; give a LAN broadcast
address (e.g. "192.168.1.255", or "255.255.255.255") to announce there.
A datagram that is not a well-formed beacon is ignored. A fingerprint says
which key the instance will present; connecting still needs that key in
the trust file.
"""
from __future__ import annotations

import json
import re
import socket
import threading
import time
from dataclasses import dataclass

BEACON_PORT = 5670
BEACON_ADDRESS = "127.255.255.255"
MAX_BEACON_BYTES = 512
_HEX = re.compile(r"^[0-9a-f]+$")


@dataclass(frozen=True)
class Heard:
    """An instance heard announcing itself."""

    name: str
    instance: str
    host: str          # the address its beacon came from
    port: int          # where it listens
    fingerprint: str   # of its public key
    last_heard: float  # time.monotonic()

    @property
    def endpoint(self) -> str:
        return f"tcp://{self.host}:{self.port}"


def beacon_bytes(name: str, instance: str, port: int, fingerprint: str) -> bytes:
    return json.dumps({"app": "openflipper", "v": 1, "name": name, "instance": instance, "port": port,
                       "fingerprint": fingerprint}, separators=(",", ":")).encode()


def parse_beacon(data: bytes, host: str) -> Heard | None:
    """The instance a datagram announces, or None when it is no beacon of ours."""
    if len(data) > MAX_BEACON_BYTES:
        return None
    try:
        b = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        return None
    if not isinstance(b, dict) or b.get("app") != "openflipper" or b.get("v") != 1:
        return None
    name, instance, port, fp = b.get("name"), b.get("instance"), b.get("port"), b.get("fingerprint")
    if not (isinstance(name, str) and len(name) <= 64 and isinstance(instance, str) and len(instance) == 32
            and _HEX.match(instance) and isinstance(port, int) and not isinstance(port, bool) and 0 < port < 65536
            and isinstance(fp, str) and len(fp) == 16 and _HEX.match(fp)):
        return None
    return Heard(name, instance, host, port, fp, time.monotonic())


def _listen_socket(address: str, port: int) -> socket.socket:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)  # several instances on one machine
    s.bind(("" if address == "255.255.255.255" else address, port))
    return s


class Discovery:
    """Announces one instance (when given what to announce) and records what it hears."""

    def __init__(self, *, port: int = BEACON_PORT, address: str = BEACON_ADDRESS, interval_s: float = 1.0,
                 announce: bytes | None = None, own_instance: str = "", forget_after_s: float | None = None):
        self.port, self.address, self.interval_s = port, address, interval_s
        self.forget_after_s = forget_after_s if forget_after_s is not None else 5 * interval_s
        self._announce, self._own = announce, own_instance
        self._heard: dict[str, Heard] = {}
        self.ignored = 0  # datagrams that were no beacon
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._rx = _listen_socket(address, port)
        self._rx.settimeout(min(0.2, interval_s))
        self._tx = None
        if announce is not None:
            self._tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self._tx.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
        self._thread = threading.Thread(target=self._run, name="openflipper-discovery", daemon=True)
        self._thread.start()

    def heard(self) -> list[Heard]:
        """The instances heard within `forget_after_s`, this one excepted, by name."""
        now = time.monotonic()
        with self._lock:
            return sorted((h for h in self._heard.values() if now - h.last_heard <= self.forget_after_s),
                          key=lambda h: (h.name, h.instance))

    def _run(self) -> None:
        next_beacon = 0.0
        while not self._stop.is_set():
            now = time.monotonic()
            if self._tx is not None and now >= next_beacon:
                try:
                    self._tx.sendto(self._announce, (self.address, self.port))
                except OSError:
                    pass  # no route now (interface down): try again next interval
                next_beacon = now + self.interval_s
            try:
                data, (host, _port) = self._rx.recvfrom(MAX_BEACON_BYTES + 1)
            except (socket.timeout, OSError):
                continue
            h = parse_beacon(data, host)
            if h is None:
                self.ignored += 1
            elif h.instance != self._own:
                with self._lock:
                    self._heard[h.instance] = h

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
        self._rx.close()
        if self._tx is not None:
            self._tx.close()


def discover(seconds: float = 2.0, *, port: int = BEACON_PORT, address: str = BEACON_ADDRESS) -> list[Heard]:
    """Listens for `seconds` and returns the instances heard."""
    d = Discovery(port=port, address=address, interval_s=min(1.0, seconds), forget_after_s=seconds + 1)
    try:
        time.sleep(seconds)
        return d.heard()
    finally:
        d.stop()

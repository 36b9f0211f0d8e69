"""The ZeroMQ links of one instance, served by one I/O thread.

A listening instance binds one ROUTER socket (CURVE server; every
connection is authenticated by the ZAP handler against the trust file
before any of its messages is read); each address it connects to gets a
DEALER socket (CURVE client, which checks the server's key). Every link
carries messages both ways.

The I/O thread owns the sockets: it receives, checks each message
(messages.decode), answers and tracks peers (hello / bye / heartbeats; a
silent peer is dropped after `timeout_s`), and hands checked messages to
`deliver(peer, message)`. Other threads talk to it through a queue and an
inproc wake-up socket; at most one wake is in that socket at a time (a flag
says one is pending), so a burst of sends can never find it full and leave
an op queued with nothing to wake the thread for it.

A stream of states where only the newest matters (a view's camera) is sent
with ``send(..., latest=key)``: a message replaces the one of the same key
that the I/O thread has not sent yet, so a sender faster than the thread
(or than the GIL lets it run) leaves no backlog of stale states, and the
newest one always goes out. Superseded messages are counted in
``superseded``; messages of other kinds are never conflated.
"""
from __future__ import annotations

import json
import logging
import queue
import threading
import time
from dataclasses import dataclass, field
from typing import Callable

import zmq
from zmq.auth.thread import ThreadAuthenticator
from zmq.utils.monitor import recv_monitor_message

from ..logging_bridge import log as _log
from .keys import Keys, fingerprint
from .messages import HARD_LIMIT_FACTOR, MAX_HEADER_BYTES, Message, MessageError, decode

ZAP_DOMAIN = "openflipper"


def log(level: int, message: str) -> None:
    _log(level, "net", message)


@dataclass
class Peer:
    """One link to another instance; fields are filled by its hello messages."""

    link: str                      # "in:<routing id hex>" or "out:<endpoint>"
    fingerprint: str               # of the key it authenticated with
    name: str = ""
    instance: str = ""             # the peer's instance id (32 hex digits)
    role: str = ""
    accepts: tuple[str, ...] = ()
    port: int | None = None
    last_seen: float = 0.0
    refused: int = 0               # messages of it refused so far
    received: int = 0
    _routing_id: bytes = field(default=b"", repr=False)

    @property
    def direction(self) -> str:
        return "in" if self.link.startswith("in:") else "out"

    @property
    def endpoint(self) -> str:
        return self.link[4:] if self.direction == "out" else ""

    @property
    def ready(self) -> bool:
        return bool(self.instance)

    def describe(self) -> str:
        who = self.name or "?"
        return f"{who} ({self.fingerprint}{', ' + self.endpoint if self.endpoint else ''})"


class _Limiter:
    """At most one log line per key and period; counts what it held back."""

    def __init__(self, period_s: float = 10.0):
        self.period, self._last, self._held = period_s, {}, {}

    def __call__(self, key, level: int, message: str) -> None:
        now = time.monotonic()
        if now - self._last.get(key, -1e9) < self.period:
            self._held[key] = self._held.get(key, 0) + 1
            return
        held = self._held.pop(key, 0)
        self._last[key] = now
        log(level, message + (f" ({held} more like it not logged)" if held else ""))


class _TrustedKeys:
    """The ZAP credentials provider: a peer's key must be in the trust file."""

    def __init__(self, keys: Keys, limiter: _Limiter):
        self.keys, self.limiter = keys, limiter

    def callback(self, domain: str, key: bytes) -> bool:
        if key in self.keys.trusted:
            return True
        fp = fingerprint(key)
        self.limiter(("zap", key), logging.WARNING, f"refused a connection: key {fp} is not in the trust file")
        return False


class Transport:
    def __init__(self, keys: Keys, *, bind: list[str], instance: str, hello: Callable[[int | None], dict],
                 deliver: Callable[[Peer, Message], None], max_message_bytes: int,
                 heartbeat_s: float = 1.0, timeout_s: float = 5.0):
        self.keys, self.instance, self._hello, self._deliver = keys, instance, hello, deliver
        self.max_message_bytes, self.heartbeat_s, self.timeout_s = max_message_bytes, heartbeat_s, timeout_s
        self._limiter = _Limiter()
        self._lock = threading.Lock()
        self._peers: dict[str, Peer] = {}
        self._seq = 0
        self._ops: queue.SimpleQueue = queue.SimpleQueue()
        self._latest: dict[str, tuple[list[str], list[bytes]]] = {}  # key -> newest unsent (links, frames)
        self.superseded = 0  # conflated messages replaced by a newer one before they were sent
        self.ctx = zmq.Context()
        self._auth = ThreadAuthenticator(self.ctx, log=logging.getLogger("openflipper.net.zap"))
        self._auth.start()
        self._auth.configure_curve_callback(domain=ZAP_DOMAIN, credentials_provider=_TrustedKeys(keys, self._limiter))
        wake = f"inproc://wake-{id(self)}"
        self._wake_rx = self.ctx.socket(zmq.PAIR)
        self._wake_rx.bind(wake)
        self._wake_tx = self.ctx.socket(zmq.PAIR)
        self._wake_tx.connect(wake)
        self._wake_lock = threading.Lock()
        self._wake_pending = False  # a wake is in the socket and the I/O thread has not taken it yet
        self.router = None
        self.bound: list[str] = []
        try:
            if bind:
                self.router = self._socket(zmq.ROUTER)
                self.router.curve_server = True
                self.router.zap_domain = ZAP_DOMAIN.encode()
                self.router.router_mandatory = 1
                for address in bind:
                    self.router.bind(address)
                    self.bound.append(self.router.last_endpoint.decode())
        except zmq.ZMQError as exc:
            self._close()
            raise OSError(f"cannot listen on {', '.join(bind)}: {exc}") from None
        self.port = int(self.bound[0].rsplit(":", 1)[1]) if self.bound else None
        self._dealers: dict[str, zmq.Socket] = {}
        self._monitors: dict[zmq.Socket, str] = {}
        self._handshake: dict[str, int] = {}
        self._stopping = False
        self._thread = threading.Thread(target=self._run, name="openflipper-net", daemon=True)
        self._thread.start()

    # -- called from any thread ------------------------------------------
    def connect(self, endpoint: str, server_key: bytes) -> None:
        self._op(("connect", endpoint, server_key))

    def disconnect(self, endpoint: str) -> None:
        self._op(("disconnect", endpoint))

    def send(self, links: list[str], kind: str, body: dict, blobs: list[bytes] | None = None,
             latest: str | None = None) -> int:
        """Queues a message to the given links; returns its sequence number.

        With `latest`, the message replaces an unsent one of the same key (see the module doc)."""
        with self._lock:
            self._seq += 1
            seq = self._seq
        frames = Message(kind, body, self.instance, seq, list(blobs or [])).frames()
        if latest is None:
            self._op(("send", links, frames))
            return seq
        with self._lock:
            queued = latest in self._latest
            self._latest[latest] = (links, frames)
            self.superseded += queued
        if not queued:  # else the op already queued for this key sends this newer message
            self._op(("latest", latest))
        return seq

    def peers(self) -> list[Peer]:
        with self._lock:
            return [p for p in self._peers.values() if p.ready]

    def stop(self) -> None:
        if self._thread.is_alive():
            self._op(("stop",))
            self._thread.join(timeout=10)
        self._close()

    def _op(self, op: tuple) -> None:
        self._ops.put(op)
        with self._wake_lock:
            if self._wake_pending or self._wake_tx.closed:
                return  # the pending wake makes the I/O thread take this op too
            self._wake_pending = True
            self._wake_tx.send(b"")  # the only message in the socket: it cannot block

    # -- the I/O thread ----------------------------------------------------
    def _socket(self, kind: int) -> zmq.Socket:
        s = self.ctx.socket(kind)
        s.linger = 0
        s.curve_publickey, s.curve_secretkey = self.keys.public, self.keys.secret
        s.maxmsgsize = self.max_message_bytes * HARD_LIMIT_FACTOR
        s.sndhwm = s.rcvhwm = 10000
        return s

    def _run(self) -> None:
        poller = zmq.Poller()
        poller.register(self._wake_rx, zmq.POLLIN)
        if self.router is not None:
            poller.register(self.router, zmq.POLLIN)
        next_beat = time.monotonic()
        while not self._stopping:
            wait_ms = max(0, int((next_beat - time.monotonic()) * 1000))
            for sock, _ in poller.poll(wait_ms):
                if sock is self._wake_rx:
                    with self._wake_lock:
                        while self._wake_rx.poll(0):
                            self._wake_rx.recv()
                        self._wake_pending = False  # ops queued from now on send a new wake
                    self._run_ops(poller)
                elif sock is self.router:
                    self._drain(sock, inbound=True)
                elif sock in self._monitors:
                    self._monitor_event(sock)
                else:
                    self._drain(sock, inbound=False)
            if time.monotonic() >= next_beat:
                self._heartbeat()
                next_beat = time.monotonic() + self.heartbeat_s
        self._send_all("bye", {})

    def _run_ops(self, poller: zmq.Poller) -> None:
        while True:
            try:
                op = self._ops.get_nowait()
            except queue.Empty:
                return
            if op[0] == "send":
                for link in op[1]:
                    self._send_frames(link, op[2])
            elif op[0] == "latest":
                with self._lock:
                    links, frames = self._latest.pop(op[1])
                for link in links:
                    self._send_frames(link, frames)
            elif op[0] == "connect":
                self._connect(poller, op[1], op[2])
            elif op[0] == "disconnect":
                self._disconnect(poller, op[1])
            elif op[0] == "stop":
                self._stopping = True

    def _connect(self, poller: zmq.Poller, endpoint: str, server_key: bytes) -> None:
        if endpoint in self._dealers:
            return
        s = self._socket(zmq.DEALER)
        s.curve_serverkey = server_key
        monitor = s.get_monitor_socket(zmq.EVENT_HANDSHAKE_SUCCEEDED | zmq.EVENT_HANDSHAKE_FAILED_AUTH
                                       | zmq.EVENT_HANDSHAKE_FAILED_PROTOCOL | zmq.EVENT_HANDSHAKE_FAILED_NO_DETAIL
                                       | zmq.EVENT_DISCONNECTED)
        s.connect(endpoint)
        self._dealers[endpoint] = s
        self._monitors[monitor] = endpoint
        poller.register(s, zmq.POLLIN)
        poller.register(monitor, zmq.POLLIN)
        with self._lock:
            self._peers[f"out:{endpoint}"] = Peer(f"out:{endpoint}", fingerprint(server_key), last_seen=time.monotonic())
        self._send_frames(f"out:{endpoint}", self._hello_frames())

    def _disconnect(self, poller: zmq.Poller, endpoint: str) -> None:
        s = self._dealers.pop(endpoint, None)
        if s is None:
            return
        self._send_frames(f"out:{endpoint}", Message("bye", {}, self.instance, 0).frames())
        for monitor, ep in list(self._monitors.items()):
            if ep == endpoint:
                poller.unregister(monitor)
                del self._monitors[monitor]
                s.disable_monitor()
                monitor.close(linger=0)
        poller.unregister(s)
        s.close(linger=200)
        with self._lock:
            self._peers.pop(f"out:{endpoint}", None)

    def _monitor_event(self, monitor: zmq.Socket) -> None:
        endpoint = self._monitors[monitor]
        try:
            event = recv_monitor_message(monitor, zmq.NOBLOCK)["event"]
        except zmq.Again:
            return
        if self._handshake.get(endpoint) == event:
            return  # a reconnect repeating the last outcome
        self._handshake[endpoint] = event
        if event == zmq.EVENT_HANDSHAKE_SUCCEEDED:
            log(logging.INFO, f"connected to {endpoint} (encrypted, server key checked)")
            self._send_frames(f"out:{endpoint}", self._hello_frames())
        elif event == zmq.EVENT_HANDSHAKE_FAILED_AUTH:
            log(logging.WARNING, f"{endpoint} refused this instance's key {self.keys.fingerprint} (not in its trust file)")
        elif event in (zmq.EVENT_HANDSHAKE_FAILED_PROTOCOL, zmq.EVENT_HANDSHAKE_FAILED_NO_DETAIL):
            log(logging.WARNING, f"handshake with {endpoint} failed: the server's key is not the trusted one")
        elif event == zmq.EVENT_DISCONNECTED:
            log(logging.INFO, f"disconnected from {endpoint} (reconnecting)")

    def _drain(self, sock: zmq.Socket, inbound: bool) -> None:
        for _ in range(1000):  # bounded, so that a flood cannot starve the other sockets
            try:
                frames = sock.recv_multipart(zmq.NOBLOCK, copy=False)
            except zmq.Again:
                return
            if inbound:
                routing_id, frames = frames[0].bytes, frames[1:]
                link = f"in:{routing_id.hex()}"
                key = frames[0].get("User-Id") if frames else ""
            else:
                endpoint = next(ep for ep, s in self._dealers.items() if s is sock)
                link, routing_id, key = f"out:{endpoint}", b"", ""
            self._received(link, routing_id, key, [f.bytes for f in frames])

    def _received(self, link: str, routing_id: bytes, key: str, frames: list[bytes]) -> None:
        with self._lock:
            peer = self._peers.get(link)
            if peer is None:
                peer = self._peers[link] = Peer(link, fingerprint(key) if key else "?", _routing_id=routing_id)
            peer.last_seen = time.monotonic()
        try:
            msg = decode(frames, self.max_message_bytes)
            if msg.kind != "hello" and not peer.ready:
                raise MessageError(f"{msg.kind} before hello")
            if peer.ready and msg.origin != peer.instance and msg.kind != "hello":
                raise MessageError("origin is not the instance that said hello on this link")
        except MessageError as exc:
            peer.refused += 1
            self._limiter((link, str(exc)[:40]), logging.WARNING, f"refused a message from {peer.describe()}: {exc}")
            if not _looks_like(frames, b'"refused"'):
                self._send_frames(link, Message("refused", {"seq": _seq_of(frames), "kind": _kind_of(frames),
                                                            "reason": str(exc)[:1000]}, self.instance, 0).frames())
            return
        peer.received += 1
        if msg.kind == "hello":
            self._hello_from(peer, msg)
        elif msg.kind == "bye":
            self._gone(link, "left")
        elif msg.kind == "refused":
            log(logging.WARNING, f"peer {peer.describe()} refused our {msg.body['kind']} #{msg.body['seq']}: {msg.body['reason']}")
        else:
            self._deliver(peer, msg)

    def _hello_from(self, peer: Peer, msg: Message) -> None:
        first = not peer.ready
        if peer.ready and peer.instance != msg.origin:
            log(logging.INFO, f"{peer.describe()} is now instance {msg.origin[:8]} (restarted)")
            first = True
        with self._lock:
            peer.name, peer.instance, peer.role = msg.body["name"], msg.origin, msg.body["role"]
            peer.accepts, peer.port = tuple(msg.body["accepts"]), msg.body.get("port")
        if first:
            log(logging.INFO, f"peer {peer.describe()} joined as {peer.role}")
            if peer.direction == "in":
                self._send_frames(peer.link, self._hello_frames())
            self._deliver(peer, msg)

    def _hello_frames(self) -> list[bytes]:
        return Message("hello", self._hello(self.port), self.instance, 0).frames()

    def _heartbeat(self) -> None:
        now = time.monotonic()
        with self._lock:
            silent = [p for p in self._peers.values() if p.direction == "in" and now - p.last_seen > self.timeout_s]
            for p in silent:
                del self._peers[p.link]
        for p in silent:
            if p.ready:
                self._announce_gone(p, f"went silent for {self.timeout_s:g} s")
        self._send_all("hello", self._hello(self.port))
        with self._lock:  # an outbound link stays (ZeroMQ reconnects); its peer is gone until it says hello
            stale = [p for p in self._peers.values() if p.direction == "out" and p.ready and now - p.last_seen > self.timeout_s]
        for p in stale:
            self._announce_gone(Peer(p.link, p.fingerprint, p.name, p.instance), f"went silent for {self.timeout_s:g} s")
            with self._lock:
                p.instance, p.name = "", ""

    def _send_all(self, kind: str, body: dict) -> None:
        frames = Message(kind, body, self.instance, 0).frames()
        with self._lock:
            links = [p.link for p in self._peers.values() if p.ready or p.direction == "out"]
        for link in links:
            self._send_frames(link, frames)

    def _send_frames(self, link: str, frames: list[bytes]) -> None:
        try:
            if link.startswith("out:"):
                sock = self._dealers.get(link[4:])
                if sock is not None:
                    sock.send_multipart(frames, zmq.NOBLOCK)
            elif self.router is not None:
                with self._lock:
                    peer = self._peers.get(link)
                if peer is not None:
                    self.router.send_multipart([peer._routing_id, *frames], zmq.NOBLOCK)
        except zmq.Again:
            self._limiter(("full", link), logging.WARNING, f"send queue to {link} is full; dropping messages")
        except zmq.ZMQError as exc:  # EHOSTUNREACH: the peer's connection is gone
            self._gone(link, f"disconnected ({exc.strerror})")

    def _gone(self, link: str, why: str) -> None:
        with self._lock:
            peer = self._peers.pop(link, None)
        if peer is not None and peer.ready:
            self._announce_gone(peer, why)

    def _announce_gone(self, peer: Peer, why: str) -> None:
        log(logging.INFO, f"peer {peer.describe()} {why}")
        self._deliver(peer, Message("bye", {}, peer.instance, 0))

    def _close(self) -> None:
        with self._wake_lock:
            for s in (self._wake_tx, self._wake_rx):
                s.close(linger=0)
        for s in getattr(self, "_monitors", {}):
            s.close(linger=0)
        for s in [*getattr(self, "_dealers", {}).values(), *([self.router] if self.router is not None else [])]:
            s.close(linger=200)  # ms: time for the last bye to leave
        self._auth.stop()
        self.ctx.destroy(linger=0)


def _looks_like(frames: list[bytes], needle: bytes) -> bool:
    return bool(frames) and needle in frames[0][:200]


def _header_field(frames: list[bytes], name: str):
    """A field of a refused message's header, for the reply (None when there is none to read)."""
    if not frames or len(frames[0]) > MAX_HEADER_BYTES:
        return None
    try:
        header = json.loads(frames[0])
    except ValueError:
        return None
    return header.get(name) if isinstance(header, dict) else None


def _seq_of(frames: list[bytes]) -> int:
    seq = _header_field(frames, "seq")
    return seq if isinstance(seq, int) and not isinstance(seq, bool) and 0 <= seq < 2**63 else 0


def _kind_of(frames: list[bytes]) -> str:
    kind = _header_field(frames, "kind")
    return kind[:64] if isinstance(kind, str) else "?"

"""Network: one instance's membership in a group of synchronized instances.

    net = scene.network.start(role="both", bind="127.0.0.1:5899", connect=["tcp://127.0.0.1:5900"], keys="~/keys")
    net.share_view(view)          # stream this view's camera, follow and show the peers' cameras
    net.process_events()          # send what changed, apply what arrived (the app calls it per frame)
    net.role = "client"           # at run time
    net.peers                     # who is connected
    net.filter("bob", take="view")
    net.accept_work = True        # run peers' scene.network.map work (work.py)
    net.map("smoother.smooth", meshes, iterations=3)   # ... or hand this one's out
    net.pump()                    # the scene's event loop processes the network (the app)
    net.stop()

Roles say which way scene messages go: a "server" sends its changes and
views and takes none, a "client" takes the peers' and sends none, "both"
does both. Who listens (``bind``) and who dials (``connect``) is separate:
any instance may do either or both, and every link carries messages both
ways. Received messages are applied on the thread that calls
``process_events`` (the scene's thread), never on the network's own.
"""
from __future__ import annotations

import logging
import os
import queue
import socket
import threading
import time
import uuid
from dataclasses import dataclass
from typing import Iterable

from .catch_up import CatchUp
from .commands import CommandSync, command_kind
from .content import ContentStore
from .discovery import BEACON_ADDRESS, BEACON_PORT, Discovery, Heard, beacon_bytes
from .filters import Filter, FilterRules, Patterns
from .keys import Keys, as_keys
from .messages import CONTROL_KINDS, MAX_MESSAGE_BYTES, ROLES, VALIDATORS, Message
from .transport import Peer, Transport, log
from .view_sync import SharedView
from .work import WORK_KINDS, MapResult, WorkSync


@dataclass(frozen=True)
class PeerInfo:
    """A connected instance as `net.peers` lists it."""

    name: str
    instance: str
    role: str
    fingerprint: str
    direction: str     # "in": it connected to us; "out": we connected to it
    endpoint: str      # for "out" links
    filter: Filter


def endpoint(address) -> str:
    """"tcp://h:p", "h:p" or a port (on 127.0.0.1) as a ZeroMQ endpoint."""
    if isinstance(address, int):
        return f"tcp://127.0.0.1:{address}"
    address = str(address)
    if "://" in address:
        return address
    if ":" not in address:
        raise ValueError(f"address {address!r}: give tcp://host:port, host:port or a port")
    return f"tcp://{address}"


class Network:
    def __init__(self, scene, *, role: str = "both", bind=None, connect: Iterable = (), keys=None,
                 name: str | None = None, max_message_bytes: int = MAX_MESSAGE_BYTES, heartbeat_s: float = 1.0,
                 timeout_s: float = 5.0, discovery: bool | str = False, beacon_port: int = BEACON_PORT,
                 beacon_interval_s: float = 1.0, content=None, catch_up: bool = True, accept_work: bool = False):
        self.scene = scene
        self.role = role
        self.name = (name or f"{socket.gethostname()}-{os.getpid()}")[:64]
        self.instance = uuid.uuid4().hex
        self.keys: Keys = as_keys(keys)
        self.filters = FilterRules()
        self.shared_views: list[SharedView] = []
        self.dropped: dict[str, int] = {}  # message kinds not taken (role or filter), by kind
        self.refused: dict[str, int] = {}  # peers' commands this instance's replay refused, by op
        self._inbox: queue.SimpleQueue = queue.SimpleQueue()
        self._clock = time.monotonic
        self.work = WorkSync(self)
        self.work.accept_work = bool(accept_work)
        connect = list(connect or ())
        binds = [bind] if isinstance(bind, (str, int)) else list(bind or ())
        if not binds and not connect and role in ("server", "both"):
            binds = ["tcp://127.0.0.1:*"]  # loopback only unless an address is given
        self.transport = Transport(self.keys, bind=[endpoint(b) for b in binds], instance=self.instance,
                                   hello=self._hello, deliver=lambda p, m: self._inbox.put((p, m)),
                                   max_message_bytes=max_message_bytes, heartbeat_s=heartbeat_s, timeout_s=timeout_s)
        self.discovery: Discovery | None = None
        self.commands = CommandSync(self, ContentStore(content))
        self.catch_up = CatchUp(self, catch_up)
        try:
            for target in connect:
                self.connect(target)
            if discovery:
                address = discovery if isinstance(discovery, str) else BEACON_ADDRESS
                self.discovery = Discovery(port=beacon_port, address=address, interval_s=beacon_interval_s,
                                           announce=self._beacon(), own_instance=self.instance)
        except BaseException:
            self.commands.close()
            self.transport.stop()
            raise
        log(logging.INFO, f"instance {self.name} ({self.keys.fingerprint}) started as {role}"
                          f"{' on ' + ', '.join(self.addresses) if self.addresses else ''}")

    # -- configuration --------------------------------------------------------
    @property
    def role(self) -> str:
        return self._role

    @role.setter
    def role(self, value: str) -> None:
        if value not in ROLES:
            raise ValueError(f"role must be one of {', '.join(ROLES)}, got {value!r}")
        self._role = value  # the next heartbeat's hello tells the peers

    @property
    def accept_work(self) -> bool:
        """Whether this instance runs peers' map work (told to the peers by the next heartbeat)."""
        return self.work.accept_work

    @accept_work.setter
    def accept_work(self, value: bool) -> None:
        self.work.accept_work = bool(value)

    def map(self, function, objects, *, local: bool = True, window: int = 2, timeout: float | None = None,
            **params) -> list[MapResult]:
        """Runs a registered function ("plugin.function") on each object: on the connected instances
        that accept work (at most `window` objects each at a time) and, with `local`, here too;
        the results come back as commands (recorded here) and a peer that disappears has its
        pending objects done here. Returns one MapResult per object, in order (see work.py)."""
        return self.work.map(function, objects, local=local, window=window, timeout=timeout, **params)

    @property
    def addresses(self) -> list[str]:
        """The endpoints this instance listens on (ports resolved)."""
        return list(self.transport.bound)

    @property
    def address(self) -> str | None:
        return self.addresses[0] if self.addresses else None

    def connect(self, target, key: bytes | str | None = None) -> None:
        """Dials another instance: "tcp://h:p", "name@tcp://h:p", or a discovered Heard.

        The server must present a trusted key: `key` (a z85 key or a trusted name), the
        trusted key named before "@", the key with a Heard's fingerprint, or the only
        trusted key besides this instance's own."""
        if isinstance(target, Heard):
            server_key = self.keys.trusted_by_fingerprint(target.fingerprint)
            if server_key is None:
                raise ValueError(f"{target.name} at {target.endpoint} presents key {target.fingerprint}, "
                                 "which is not in the trust file")
            self.transport.connect(target.endpoint, server_key)
            self.catch_up.dialed()
            return
        target = str(target)
        named, _, address = target.rpartition("@")
        self.transport.connect(endpoint(address), self._server_key(key or named or None, address))
        self.catch_up.dialed()

    def disconnect(self, target) -> None:
        self.transport.disconnect(endpoint(str(target).rpartition("@")[2]))

    def _server_key(self, key, address: str) -> bytes:
        if key is not None:
            for k, n in self.keys.trusted.items():
                if n == key or k == (key.encode() if isinstance(key, str) else key):
                    return k
            if isinstance(key, (bytes, str)) and len(key) == 40:
                raise ValueError(f"the key given for {address} is not in the trust file")
            raise ValueError(f"no trusted key is named {key!r} (trusted: {', '.join(sorted(self.keys.trusted.values()))})")
        others = [k for k in self.keys.trusted if k != self.keys.public]
        if len(others) == 1:
            return others[0]
        if not others and self.keys.public in self.keys.trusted:
            return self.keys.public  # instances sharing one key folder
        raise ValueError(f"say which trusted key {address} presents: name@{address} "
                         f"(trusted: {', '.join(sorted(self.keys.trusted.values()))})")

    def filter(self, peer: str = "*", send: Patterns = None, take: Patterns = None) -> Filter:
        """Sets which message kinds go to and come from a peer (name, instance id, fingerprint or "*")."""
        flt = Filter(send, take)
        self.filters.set(peer, flt)
        return flt

    def trust(self, public, name: str | None = None) -> None:
        """Trusts another public key from now on (saved to the trust file)."""
        self.keys.trust(public, name, save=self.keys.folder is not None)

    # -- peers -----------------------------------------------------------------
    def _filter_of(self, p: Peer) -> Filter:
        return self.filters.for_peer(p.instance, p.fingerprint, p.name)

    @property
    def peers(self) -> list[PeerInfo]:
        """The connected instances, one entry each (an outbound link preferred)."""
        by_instance: dict[str, Peer] = {}
        for p in sorted(self.transport.peers(), key=lambda p: p.direction != "out"):
            by_instance.setdefault(p.instance, p)
        return [PeerInfo(p.name, p.instance, p.role, p.fingerprint, p.direction, p.endpoint, self._filter_of(p))
                for p in sorted(by_instance.values(), key=lambda p: (p.name, p.instance))]

    def wait_for_peers(self, count: int, timeout: float = 10.0) -> list[PeerInfo]:
        """Processes events until `count` peers are connected; raises TimeoutError after timeout."""
        deadline = time.monotonic() + timeout
        while len(self.peers) < count:
            if time.monotonic() > deadline:
                raise TimeoutError(f"{len(self.peers)} of {count} peers after {timeout} s: {self.peers}")
            self.process_events(timeout=0.02)
        return self.peers

    # -- messages --------------------------------------------------------------
    def send(self, kind: str, body: dict, blobs: list[bytes] | None = None, filter_kind: str | None = None,
             latest: str | None = None) -> int:
        """Sends a message to every peer whose filter lets it through; returns the peers reached.

        Filters match filter_kind (default: kind). A client sends no scene messages (control
        messages excepted). With `latest` (a stream's key), the message replaces one of that
        key not yet sent (Transport.send)."""
        if kind not in VALIDATORS:
            raise ValueError(f"unknown message kind {kind!r} (known: {', '.join(sorted(VALIDATORS))})")
        targets = self.targets(kind, filter_kind)
        if targets:
            self.transport.send(list(targets.values()), kind, body, blobs, latest=latest)
        return len(targets)

    def targets(self, kind: str, filter_kind: str | None = None) -> dict[str, str]:
        """The peers a message of `kind` goes to, as {instance: link} (one link per instance)."""
        if self._role == "client" and kind not in CONTROL_KINDS:
            return {}
        targets: dict[str, str] = {}
        for p in sorted(self.transport.peers(), key=lambda p: p.direction != "out"):
            if p.instance not in targets and self._filter_of(p).sends(filter_kind or kind):
                targets[p.instance] = p.link
        return targets

    def process_events(self, timeout: float = 0.0) -> int:
        """Sends changed views, then applies the messages that arrived; waits up to timeout for one.

        Returns how many messages were applied."""
        now = self._clock()
        for shared in self.shared_views:
            shared.tick(now)
        applied = 0
        if self.commands.waiting and not self.catch_up.brings_objects:
            applied += self.commands.release()   # no catch-up came (see catch_up.py)
        while True:
            try:
                peer, msg = self._inbox.get(timeout=timeout) if timeout > 0 and applied == 0 else self._inbox.get_nowait()
            except queue.Empty:
                return applied
            timeout = 0
            applied += self._apply(peer, msg)

    def pump(self, rate: float = 60.0) -> None:
        """Has the scene's event loop process this network's events: a thread posts a
        "NetworkPump" event to the scene at most `rate` times a second, and its handler calls
        process_events on the thread that delivers the scene's events (in the desktop app the
        GUI thread, which drains posted events as they come; elsewhere scene.process_events()).
        Stopped by stop()."""
        if getattr(self, "_pump", None) is not None:
            return
        pending = threading.Event()
        done = threading.Event()

        def on_pump(_event) -> None:
            pending.clear()
            if self.transport is not None:
                self.process_events()

        def post() -> None:
            while not done.wait(1.0 / rate):
                if not pending.is_set() and (not self._inbox.empty() or self.shared_views
                                             or self.commands.waiting):
                    pending.set()
                    self.scene.post("NetworkPump", {})

        subscription = self.scene.subscribe("NetworkPump", on_pump)
        thread = threading.Thread(target=post, name=f"openflipper-net-pump-{self.name}", daemon=True)
        self._pump = (done, thread, subscription)
        thread.start()

    def _stop_pump(self) -> None:
        pump = getattr(self, "_pump", None)
        if pump is not None:
            done, thread, subscription = pump
            done.set()
            thread.join(timeout=5)
            self.scene.unsubscribe(subscription)
            self._pump = None

    def run(self, seconds: float, rate: float = 60.0) -> None:
        """Processes events for `seconds` (a script's event loop)."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.process_events(timeout=min(1.0 / rate, max(0.0, end - time.monotonic())))

    def _apply(self, peer: Peer, msg: Message) -> int:
        if msg.kind == "bye":
            for shared in self.shared_views:
                shared.peer_gone(peer)
            return self.catch_up.finish(peer, None)
        if msg.kind == "hello":
            self.catch_up.joined(peer)
            return 0
        if msg.kind == "catch_up":
            self.catch_up.answer(peer)
            return 0
        if msg.kind == "caught_up":
            return self.catch_up.finish(peer, msg.body)
        if msg.kind == "work":
            self.work.serve(peer, msg)
            return 1
        if msg.kind == "work_result":
            self.work.result(peer, msg)
            return 1
        kind, command = msg.kind, None
        if msg.kind == "command":
            command = self.commands.parse(peer, msg)   # also keeps a load's file, even when held
            if command is None or self.catch_up.holds(peer, msg):
                return 0
            kind = command_kind(command.op, command.label)
        if self._role == "server" or not self._filter_of(peer).takes(kind):
            self.dropped[kind] = self.dropped.get(kind, 0) + 1
            return 0
        if msg.kind == "view":
            for shared in self.shared_views:
                shared.receive(peer, msg.body)
        elif msg.kind == "command":
            return int(self.commands.apply(peer, command, msg.body))
        return 1

    # -- views -----------------------------------------------------------------
    def share_view(self, view, *, label: str = "main", send: bool = True, follow: bool = True,
                   show_peers: bool = True, max_rate: float = 60.0) -> SharedView:
        """Takes part in view synchronization with `view` (see view_sync.py)."""
        shared = SharedView(self, view, label, send, follow, show_peers, max_rate)
        self.shared_views.append(shared)
        return shared

    def unshare_view(self, shared: SharedView) -> None:
        shared.close()
        self.shared_views.remove(shared)

    # -- lifetime --------------------------------------------------------------
    def _hello(self, port: int | None) -> dict:
        accepts = [] if self._role == "server" else sorted(k for k in VALIDATORS
                                                           if k not in CONTROL_KINDS and k not in WORK_KINDS)
        accepts = sorted(accepts + ["work_result"] + (["work"] if self.work.accept_work else []))
        return {"name": self.name, "role": self._role, "accepts": accepts, "port": port}

    def _beacon(self) -> bytes:
        port = self.transport.port
        if not port:
            raise ValueError("discovery announces where this instance listens: give it a bind address")
        return beacon_bytes(self.name, self.instance, port, self.keys.fingerprint)

    @property
    def heard(self) -> list[Heard]:
        """The instances discovery heard (empty without discovery)."""
        return self.discovery.heard() if self.discovery else []

    @property
    def running(self) -> bool:
        return self.transport is not None

    def stop(self) -> None:
        """Says bye to the peers, closes every socket; idempotent."""
        if self.transport is None:
            return
        self._stop_pump()
        self.work.close()
        if self.discovery is not None:
            self.discovery.stop()
        self.commands.close()
        self.transport.stop()
        self.transport = None
        for shared in self.shared_views:
            shared.close()
        owner = getattr(self.scene, "_network_access", None)
        if owner is not None and owner.active is self:
            owner.active = None
        log(logging.INFO, f"instance {self.name} stopped")

    def __enter__(self) -> "Network":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    def __repr__(self) -> str:
        state = f"{self._role}, {len(self.peers)} peers" if self.transport else "stopped"
        return f"<openflipper.net.Network {self.name} {state}>"


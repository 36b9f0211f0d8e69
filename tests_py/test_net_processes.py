"""Instances in subprocesses on loopback: kill -9 of a peer; discovery of the test's own instances.

The peers are tests_py/net_peer.py, each ending by itself after a few
seconds; beacons go to a free port on the loopback broadcast address only.
"""
from __future__ import annotations

import json
import os
import selectors
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

zmq = pytest.importorskip("zmq")

import openflipper as of  # noqa: E402
from openflipper.net import Discovery, Keys  # noqa: E402

PEER = str(Path(__file__).with_name("net_peer.py"))
FAST = {"heartbeat_s": 0.2, "timeout_s": 1.0}


def pump(net, until, timeout=15.0):
    deadline = time.monotonic() + timeout
    while not until():
        if time.monotonic() > deadline:
            raise AssertionError(f"condition not met within {timeout} s (peers: {net.peers})")
        net.process_events(timeout=0.02)


class PeerProcess:
    def __init__(self, keydir, name: str, server: str, seconds: float = 25.0):
        self.proc = subprocess.Popen([sys.executable, PEER, str(keydir), name, server, str(seconds)],
                                     stdout=subprocess.PIPE, text=True, env=dict(os.environ))
        self.sel = selectors.DefaultSelector()
        self.sel.register(self.proc.stdout, selectors.EVENT_READ)
        self.last: dict = {}

    def poll(self) -> dict:
        """Its newest report (non-blocking)."""
        while self.sel.select(timeout=0):
            line = self.proc.stdout.readline()
            if not line:
                break
            self.last = json.loads(line)
        return self.last

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(timeout=10)
        self.proc.stdout.close()


@pytest.fixture
def shared_keys(tmp_path):
    Keys.create(tmp_path / "keys", "lab")  # instances sharing one key folder trust each other
    return tmp_path / "keys"


def test_kill_9_of_a_peer_leaves_the_others_working(shared_keys):
    scene = of.Scene()
    net = scene.network.start(role="both", bind="127.0.0.1:0", keys=shared_keys, name="hub", **FAST)
    view = scene.view(64, 48)
    shared = net.share_view(view, follow=False, max_rate=100)
    peers = {name: PeerProcess(shared_keys, name, net.address) for name in ("p1", "p2")}
    try:
        pump(net, lambda: sorted(p.name for p in net.peers) == ["p1", "p2"], timeout=60)
        pump(net, lambda: set(shared.remote_views) == {"p1:main", "p2:main"})
        assert sorted(view.overlays) == ["p1:main", "p2:main"]
        peers["p1"].proc.send_signal(signal.SIGKILL)
        peers["p1"].proc.wait(timeout=10)
        # Dropped after its silence, and its frustum with it.
        pump(net, lambda: [p.name for p in net.peers] == ["p2"] and view.overlays == ["p2:main"])
        # p2 still sends to the hub, and the hub's views still reach p2.
        received = shared.received
        pump(net, lambda: shared.received > received + 5)
        seen = peers["p2"].poll().get("received", 0)
        deadline = time.monotonic() + 15
        while peers["p2"].poll().get("received", 0) <= seen + 3 and time.monotonic() < deadline:
            view.camera.orbit(2.0)
            net.process_events(timeout=0.02)
        assert peers["p2"].poll()["received"] > seen + 3
        assert peers["p2"].poll()["peers"] == ["hub"]
    finally:
        for p in peers.values():
            p.stop()
        net.stop()


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_discovery_finds_the_instances_of_the_test_and_nothing_else(shared_keys):
    port = _free_udp_port()
    listener = Discovery(port=port, interval_s=0.1)
    nets = []
    try:
        for name in ("d1", "d2"):
            nets.append(of.Scene().network.start(role="both", bind="127.0.0.1:0", keys=shared_keys, name=name,
                                                 discovery=True, beacon_port=port, beacon_interval_s=0.1, **FAST))
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as noise:  # not beacons: ignored
            noise.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
            for junk in (b"hello", b'{"app": "other"}', json.dumps({"app": "openflipper", "v": 1, "name": "x",
                                                                    "instance": "zz", "port": 1,
                                                                    "fingerprint": "0"}).encode()):
                noise.sendto(junk, ("127.255.255.255", port))
        deadline = time.monotonic() + 10
        while len(listener.heard()) < 2 or listener.ignored < 3:
            assert time.monotonic() < deadline, (listener.heard(), listener.ignored)
            time.sleep(0.05)
        heard = listener.heard()
        assert {h.instance for h in heard} == {n.instance for n in nets}
        by_name = {h.name: h for h in heard}
        assert by_name["d1"].endpoint == nets[0].address and by_name["d1"].fingerprint == nets[0].keys.fingerprint
        assert by_name["d1"].host == "127.0.0.1"
        # Each instance hears the other, not itself; and can connect to what it heard.
        deadline = time.monotonic() + 10
        while [h.name for h in nets[0].heard] != ["d2"]:
            assert time.monotonic() < deadline
            time.sleep(0.05)
        nets[0].connect(nets[0].heard[0])
        pump(nets[0], lambda: [p.name for p in nets[0].peers] == ["d2"])
    finally:
        for n in nets:
            n.stop()
        listener.stop()

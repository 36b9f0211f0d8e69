"""Instances in subprocesses on loopback stay in sync: two and three instances through 1000
mixed commands end with the same arrays, bit for bit; a peer killed mid-stream (kill -9)
leaves the others working, and restarted, it catches up and takes part again. In one
process: commands that reach a (re)started instance before its catch-up has begun, about
objects only the history brings, wait for it instead of being refused; a fresh instance that
has not used a plug-in yet applies a peer's add (the plug-ins bring the types).

Every peer (tests_py/net_sync_peer.py) ends by itself after at most `seconds`; every wait
here is bounded.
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

pytest.importorskip("zmq")

from openflipper.net import Keys  # noqa: E402
from test_net_catch_up import by_stable_id  # noqa: E402
from test_net_instances import nets, pump, start  # noqa: E402,F401  (fixture)
from net_sync_peer import digest  # noqa: E402
from test_recorder import grid_mesh  # noqa: E402

PEER = str(Path(__file__).with_name("net_sync_peer.py"))


def free_ports(n: int) -> list[int]:
    socks = [socket.socket() for _ in range(n)]
    try:
        for s in socks:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


class Peer:
    def __init__(self, **cfg):
        env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(Path(__file__).parent), os.environ.get("PYTHONPATH", "")]))
        self.proc = subprocess.Popen([sys.executable, PEER, json.dumps(cfg)], stdout=subprocess.PIPE, text=True, env=env)
        self.sel = selectors.DefaultSelector()
        self.sel.register(self.proc.stdout, selectors.EVENT_READ)
        self.lines: list[dict] = []

    def poll(self) -> dict:
        while self.sel.select(timeout=0):
            line = self.proc.stdout.readline()
            if not line:
                break
            self.lines.append(json.loads(line))
        return self.lines[-1] if self.lines else {}

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(timeout=10)
        self.proc.stdout.close()


def wait_for(peers, until, timeout: float):
    deadline = time.monotonic() + timeout
    while not until():
        for p in peers:
            p.poll()
            if p.proc.poll() is not None and not p.lines[-1:] or p.poll().get("timed_out"):
                raise AssertionError(f"a peer ended early: {p.lines[-1:]}")
        assert time.monotonic() < deadline, [p.lines[-1:] for p in peers]
        time.sleep(0.05)


@pytest.fixture
def shared_keys(tmp_path):
    Keys.create(tmp_path / "keys", "lab")
    return str(tmp_path / "keys")


@pytest.mark.parametrize("n", [2, 3])
def test_instances_stay_in_sync_through_1000_mixed_commands(n, shared_keys, tmp_path):
    ports = free_ports(n)
    peers = []
    try:
        for i in range(n):
            peers.append(Peer(keys=shared_keys, name=f"i{i}", bind=f"127.0.0.1:{ports[i]}",
                              connect=[f"tcp://127.0.0.1:{p}" for p in ports[:i]], peers=n - 1, objects=n,
                              commands=1000 // n + (i < 1000 % n), done=n, seed=i, seconds=150,
                              content=str(tmp_path / f"content{i}")))
        wait_for(peers, lambda: all(p.poll().get("stage") == "state" for p in peers), timeout=160)
        ends = [p.poll() for p in peers]
        assert len(ends[0]["state"]) == n
        for end in ends[1:]:
            assert end["state"] == ends[0]["state"]
        assert all(not e["refused"] for e in ends)
        # Each recorded its own commands and applied every other's: 1000 edits, n adds, n done markers.
        assert [e["commands"] for e in ends] == [1000 + 2 * n] * n
    finally:
        for p in peers:
            p.stop()


def test_kill_9_mid_stream_and_the_restarted_peer_catches_up(shared_keys, tmp_path):
    ports = free_ports(3)
    address = [f"tcp://127.0.0.1:{p}" for p in ports]

    def peer(i: int, objects: int, seed: int) -> Peer:   # dials the ones before it; 2 peers each
        return Peer(keys=shared_keys, name=f"i{i}", bind=f"127.0.0.1:{ports[i]}", connect=address[:i], peers=2,
                    objects=objects, commands=240, done=3, seed=seed, seconds=150, content=str(tmp_path / f"c{seed}"))

    peers = {}
    try:
        peers["hub"], peers["p1"], peers["p2"] = peer(0, 3, 0), peer(1, 3, 1), peer(2, 3, 2)
        wait_for(peers.values(), lambda: peers["p1"].poll().get("sent", 0) >= 60, timeout=120)
        peers["p1"].proc.send_signal(signal.SIGKILL)    # mid-stream
        peers["p1"].proc.wait(timeout=10)
        # The others go on editing; the restarted peer (a new instance on the same port) catches up
        # from the hub's history and takes part: 4 meshes (the dead peer's stays, frozen).
        wait_for([peers["hub"], peers["p2"]], lambda: peers["hub"].poll().get("sent", 0) >= 100, timeout=120)
        peers["p1b"] = peer(1, 4, 5)
        live = ("hub", "p2", "p1b")
        wait_for([peers[k] for k in live], lambda: all(peers[k].poll().get("stage") == "state" for k in live),
                 timeout=160)
        ends = {k: peers[k].poll() for k in live}
        mine = {ends[k]["mine"] for k in live}
        sids = set(ends["hub"]["state"])
        assert len(sids) == 4 and len(mine) == 3 and mine < sids
        assert all(set(e["state"]) == sids for e in ends.values())   # the dead peer's mesh too, from the history
        # The live instances' meshes are the same everywhere, bit for bit. The dead one's last commands may
        # have reached only some peers (there is no relay), so its mesh is only checked to exist.
        for sid in mine:
            assert ends["p2"]["state"][sid] == ends["hub"]["state"][sid] == ends["p1b"]["state"][sid], sid
        assert ends["p1b"]["history"] > 60                  # it caught up from what was recorded before it came
        assert all(not e["refused"] for e in ends.values()), ends
    finally:
        for p in peers.values():
            p.stop()


def test_commands_that_come_before_the_catch_up_wait_for_the_history(nets, shared_keys):
    # What a restarted instance meets: a peer that dials it sends commands about its object
    # before the instance it dials has answered. Here that instance (a) is not even there yet.
    (port,) = free_ports(1)
    b = start(nets, shared_keys, "b", bind="127.0.0.1:0")
    mesh = b.scene.add(grid_mesh(5))
    c = start(nets, shared_keys, "c", bind="127.0.0.1:0", connect=[f"tcp://127.0.0.1:{port}"])
    b.connect(c.address)
    pump([b, c], lambda: len(b.peers) == 1 and len(c.peers) == 1 and b.catch_up.done)
    mesh.name = "edited"
    mesh.points[0] += 0.5
    b.scene._flush_writes()
    pump([b, c], lambda: c.commands.waiting == 2)
    assert not c.refused and not c.scene.objects and not c.catch_up.done
    # a comes up where c dials and catches up from b (c, not pumped meanwhile, has not asked it yet).
    a = start(nets, shared_keys, "a", bind=f"127.0.0.1:{port}", connect=[b.address])
    pump([a, b], lambda: a.catch_up.done and len(a.scene.objects) == 1)
    pump([a, b, c], lambda: c.catch_up.done and not c.commands.waiting)
    assert c.catch_up.history == 3                        # b's add, name and write, from a
    assert c.commands.waited == 2 and c.commands.duplicates == 2   # the history held both
    assert by_stable_id(c.scene) == by_stable_id(b.scene) == by_stable_id(a.scene)
    mesh.name = "live"
    pump([a, b, c], lambda: c.scene.network.ids.object(b.scene.network.ids.of(mesh)).name == "live")
    assert by_stable_id(c.scene) == by_stable_id(b.scene)
    assert not a.refused and not b.refused and not c.refused


def test_without_a_catch_up_what_waited_is_refused_after_wait_s(nets, shared_keys):
    (port,) = free_ports(1)                               # nothing ever listens there
    b = start(nets, shared_keys, "b", bind="127.0.0.1:0")
    mesh = b.scene.add(grid_mesh(4))
    c = start(nets, shared_keys, "c", bind="127.0.0.1:0", connect=[f"tcp://127.0.0.1:{port}"])
    c.catch_up.wait_s = 1.0
    b.connect(c.address)
    pump([b, c], lambda: len(b.peers) == 1 and len(c.peers) == 1)
    mesh.name = "edited"
    pump([b, c], lambda: sum(c.refused.values()) == 1, timeout=15)
    assert c.refused == {"set": 1} and c.commands.waited == 1 and not c.commands.waiting
    assert not c.catch_up.done and not c.scene.objects


def test_a_fresh_instance_takes_an_add_before_it_has_used_any_plug_in(nets, shared_keys, tmp_path):
    # The subprocess adds nothing itself, so the first TriangleMesh it meets is the peer's add.
    (port,) = free_ports(1)
    fresh = Peer(keys=shared_keys, name="fresh", bind=f"127.0.0.1:{port}", connect=[], peers=1, objects=1,
                 commands=0, done=1, seed=0, seconds=60, content=str(tmp_path / "fresh"), add=False)
    try:
        here = start(nets, shared_keys, "here", connect=[f"tcp://127.0.0.1:{port}"])
        pump([here], lambda: len(here.peers) == 1, timeout=60)
        mesh = here.scene.add(grid_mesh(5))
        mesh.name = "done-here"
        deadline = time.monotonic() + 70
        while fresh.poll().get("stage") != "state":
            assert fresh.proc.poll() is None or fresh.poll().get("stage") == "state", fresh.lines[-1:]
            assert time.monotonic() < deadline, fresh.lines[-1:]
            here.process_events(timeout=0.05)
        end = fresh.poll()
        assert not end["refused"], end["refused"]
        assert end["state"] == digest(here.scene) and len(end["state"]) == 1
    finally:
        fresh.stop()

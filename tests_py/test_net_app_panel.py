"""The Network panel's Python side (openflipper.net.app_panel), headless on loopback: Start
puts the scene on the network, processed by the scene's event loop (scene.process_events()
here stands in for the app's event pump); the rows list role, peers, filters and heard
instances; the role switch and a filter take effect; Connect on a heard instance dials it;
Stop ends it. (The Qt dock around it is not part of this branch: see README, Network.)"""
from __future__ import annotations

import socket
import time

import pytest

import openflipper as of
from openflipper.net import app_panel as panel
from test_net_instances import FAST, keys, nets, start  # noqa: F401  (fixtures)
from test_recorder import grid_mesh


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def loop(scene, others, until, timeout=10.0):
    """The app's event loop for `scene` (its pumped network included) and the peers' processing."""
    deadline = time.monotonic() + timeout
    while not until():
        assert time.monotonic() < deadline, "condition not met"
        scene.process_events()
        for n in others:
            n.process_events(timeout=0.005)
        time.sleep(0.002)


def test_the_panel_starts_lists_switches_filters_and_stops(nets, keys):
    scene = of.Scene()
    assert not panel.running(scene) and panel.status(scene) == "stopped" and panel.peer_rows(scene) == []
    net = panel.start(serve="127.0.0.1:0", keys=str(keys["dir"] / "alice"), name="app", scene=scene, **FAST)
    nets.append(net)
    with pytest.raises(RuntimeError, match="stop it first"):
        panel.start(keys=str(keys["dir"] / "alice"), scene=scene)
    b = start(nets, keys["bob"], "bob", role="both", connect=[net.address])
    loop(scene, [b], lambda: panel.peer_rows(scene) and b.peers)
    (row,) = panel.peer_rows(scene)
    assert row[:3] == ("bob", "both", "in") and row[4] == keys["bob"].fingerprint
    assert panel.role(scene) == "both" and "app" in panel.status(scene) and "1 peers" in panel.status(scene)

    panel.set_role("client", scene=scene)                 # the switch: bob hears it with the next heartbeat
    loop(scene, [b], lambda: b.peers[0].role == "client")
    mesh = scene.add(grid_mesh(4))                         # a client sends nothing ...
    b_mesh = b.scene.add(grid_mesh(5))                     # ... and takes what comes
    loop(scene, [b], lambda: len(scene.objects) == 2)
    assert len(b.scene.objects) == 1 and b.scene.objects[0] is b_mesh
    panel.set_role("both", scene=scene)

    assert panel.set_filter("bob", take="* -command.set", scene=scene).startswith("Filter(")
    assert ("bob", "*", "* -command.set") in panel.filter_rows(scene)
    loop(scene, [b], lambda: True)
    b_mesh.name = "not taken"
    b_mesh.visible = False
    loop(scene, [b], lambda: net.dropped.get("command.set", 0) == 2)
    assert scene.objects[1].name == "" and scene.objects[1].visible
    panel.clear_filter("bob", scene=scene)
    assert [r[0] for r in panel.filter_rows(scene)] == ["*"]

    panel.set_accept_work(True, scene=scene)
    loop(scene, [b], lambda: any("work" in p.accepts for p in b.transport.peers()))
    assert "accepts work" in panel.status(scene)
    with pytest.raises(ValueError, match="role"):
        panel.set_role("boss", scene=scene)
    panel.stop(scene)
    assert not panel.running(scene) and net._pump is None and panel.peer_rows(scene) == []
    assert mesh.in_scene


def test_the_panel_lists_heard_instances_and_connects_to_one(nets, keys):
    port = free_udp_port()
    scene = of.Scene()
    net = panel.start(serve="127.0.0.1:0", keys=str(keys["dir"] / "alice"), name="app", discovery=True,
                      beacon_port=port, beacon_interval_s=0.1, scene=scene, **FAST)
    nets.append(net)
    other = start(nets, keys["bob"], "bob", role="both", bind="127.0.0.1:0", discovery=True, beacon_port=port,
                  beacon_interval_s=0.1)
    loop(scene, [other], lambda: any(r[0] == "bob" for r in panel.heard_rows(scene)))
    rows = panel.heard_rows(scene)
    index = next(i for i, r in enumerate(rows) if r[0] == "bob")
    assert rows[index][1:] == (other.address, keys["bob"].fingerprint, False)
    assert all(r[0] in ("app", "bob") for r in rows)       # only the test's instances
    panel.connect_heard(index, scene=scene)
    loop(scene, [other], lambda: any(r[0] == "bob" and r[3] for r in panel.heard_rows(scene)))
    assert [r[0] for r in panel.peer_rows(scene)] == ["bob"]

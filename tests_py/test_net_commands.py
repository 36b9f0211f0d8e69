"""Scene commands between instances on loopback: what one records, the other replays
bit for bit (against the recorder's own replay of the same session); edits go both
ways on shared objects (stable ids); what arrives is recorded and replays; filters by
command kind; malformed, unknown and unpaired commands are refused and counted, and
the instance keeps serving."""
from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("zmq")

import openflipper as of  # noqa: E402
from test_net_instances import keys, nets, pair, pump  # noqa: E402,F401  (fixtures)
from test_recorder import assert_same, grid_mesh, replayed, session  # noqa: E402,F401  (fixture)


def caught_up(a, b):
    return lambda: len(b.scene.commands()) >= len(a.scene.commands())


def test_a_whole_session_reaches_the_peer_bit_for_bit_and_replays_there(nets, keys, session):
    a, b = pair(nets, keys)
    a.scene.replay(session.commands())
    n_a = len(a.scene.commands())
    pump([a, b], caught_up(a, b))
    pump([a, b], lambda: True)                       # one more round: nothing comes back
    assert not a.refused and not b.refused
    assert_same(session, b.scene)
    assert len(a.scene.commands()) == n_a            # b applied them and sent none on
    assert [c.op for c in b.scene.commands()] == [c.op for c in a.scene.commands()]
    assert_same(b.scene, replayed(b.scene.commands()))   # what arrived is recorded and replays


def test_edits_go_both_ways_on_shared_objects(nets, keys):
    a, b = pair(nets, keys)
    mesh = a.scene.add(grid_mesh(6))
    pump([a, b], lambda: len(b.scene.objects) == 1)
    copy = b.scene.objects[0]
    assert a.scene.network.ids.of(mesh) == b.scene.network.ids.of(copy)
    copy.name = "from bob"
    copy.transform = np.diag([1.0, 2.0, 3.0, 1.0])
    copy.points[:3] += 0.5                            # a write through a view, recorded before the next command
    b.scene._flush_writes()
    pump([a, b], lambda: mesh.name == "from bob" and np.array_equal(mesh.points, copy.points))
    assert np.array_equal(mesh.transform, copy.transform)
    assert a.scene.commands()[-1].op == "write" and any(c.label == "set name" for c in a.scene.commands())
    a.scene.remove(mesh)
    pump([a, b], lambda: not b.scene.objects)
    assert not a.refused and not b.refused


def test_filters_by_command_kind(nets, keys):
    a, b = pair(nets, keys)
    mesh = a.scene.add(grid_mesh(5))
    pump([a, b], lambda: len(b.scene.objects) == 1)
    b.filter("*", take="* -command.set -command.algorithm.smoother.*")
    mesh.name = "not taken"
    a.scene.plugins.smoother.smooth(mesh, iterations=2)
    mesh.visible = False                              # a set, also dropped
    a.filter("*", send="command.update")
    mesh.name = "not sent"                            # not sent at all
    mesh.update(of.Update.GEOMETRY)
    pump([a, b], lambda: b.dropped.get("command.set", 0) == 2 and b.scene.commands()[-1].op == "update")
    copy = b.scene.objects[0]
    assert copy.name == "" and copy.visible
    assert b.dropped == {"command.set": 2, "command.algorithm.smoother.smooth": 1}
    assert not np.array_equal(copy.points, mesh.points)   # the smoothing stayed on a


def test_bad_commands_are_refused_and_the_instance_keeps_serving(nets, keys):
    a, b = pair(nets, keys)
    mesh = a.scene.add(grid_mesh(4))
    pump([a, b], lambda: len(b.scene.objects) == 1)
    set_name = json.loads(a.scene.commands()[-1].to_json_text())
    set_name.pop("object", None)
    set_name.update(op="set", params={"object": {"object": 99}, "property": "name", "value": "x"}, created=[])
    call = dict(set_name, op="call", params={"plugin": "nosuch", "function": "thing"}, args={})
    a.send("command", {"ids": {}}, [b"{not json"])
    a.send("command", {"ids": {}}, [])
    a.send("command", {"ids": {"99": "0123456789ab:99"}}, [json.dumps(set_name).encode()])   # no copy of it here
    a.send("command", {"ids": {}}, [json.dumps(set_name).encode()])                          # names no shared object
    a.send("command", {"ids": {}}, [json.dumps(call).encode()])                              # no such function
    pump([a, b], lambda: sum(b.refused.values()) == 5)
    assert b.refused == {"?": 2, "set": 2, "call": 1}
    mesh.name = "still served"
    pump([a, b], lambda: b.scene.objects[0].name == "still served")

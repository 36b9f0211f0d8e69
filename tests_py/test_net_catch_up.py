"""Catch-up in one process on loopback: an instance that joins late (or restarts) takes the
history of the instance it dials and ends with the same arrays, bit for bit; commands that
arrive live while it catches up are held and none is applied twice."""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("zmq")

import openflipper as of  # noqa: E402
from test_net_instances import keys, nets, pump, start  # noqa: E402,F401  (fixtures)
from test_recorder import grid_mesh, state  # noqa: E402


def by_stable_id(scene) -> dict:
    """Every object's arrays as bytes, by stable id (local ids differ between instances)."""
    return {scene.network.ids.of_id(oid): v for oid, v in state(scene).items()}


def assert_same(a, b) -> None:
    sa, sb = by_stable_id(a), by_stable_id(b)
    assert sa.keys() == sb.keys() and len(sa) > 0
    for sid in sa:
        assert sa[sid] == sb[sid], sid


def edit(scene, mesh, k: int) -> None:
    mesh.name = f"edit {k}"
    mesh.points[k % mesh.n_vertices] += 0.01 * (k + 1)
    scene._flush_writes()
    scene.plugins.smoother.smooth(mesh, iterations=1)


def test_a_late_instance_catches_up_while_the_others_go_on(nets, keys):
    a = start(nets, keys["alice"], "alice", bind="127.0.0.1:0")
    b = start(nets, keys["bob"], "bob", bind="127.0.0.1:0", connect=[a.address])
    pump([a, b], lambda: len(a.peers) == 1 and len(b.peers) == 1)
    m1 = b.scene.add(grid_mesh(6))                 # b's object, applied on a
    m2 = a.scene.add(grid_mesh(5))
    for k in range(10):
        edit(a.scene, m2, k)
        edit(b.scene, m1, k)
    pump([a, b], lambda: len(b.scene.commands()) == len(a.scene.commands()) == 2 + 2 * 10 * 3)
    assert_same(a.scene, b.scene)
    # c joins late, dials both; b goes on editing meanwhile: its live commands wait for the history.
    c = start(nets, keys["bob"], "carol", connect=[a.address, b.address])
    for k in range(10, 15):
        edit(b.scene, m1, k)
        pump([a, b, c], lambda: True)
    pump([a, b, c], lambda: c.catch_up.done and len(c.scene.commands()) == len(a.scene.commands()) == 62 + 15)
    assert c.catch_up.history >= 62                # the history held at least what was there before c came
    assert_same(a.scene, c.scene)
    assert_same(b.scene, c.scene)
    assert not a.refused and not b.refused and not c.refused
    for m, owner in ((m1, b), (m2, a)):
        copy = c.scene.network.ids.object(owner.scene.network.ids.of(m))
        assert np.array_equal(copy.points, m.points) and copy.name == m.name


def test_without_catch_up_a_late_instance_starts_empty(nets, keys):
    a = start(nets, keys["alice"], "alice", bind="127.0.0.1:0")
    a.scene.add(grid_mesh(4))
    b = start(nets, keys["bob"], "bob", connect=[a.address], catch_up=False)
    pump([a, b], lambda: len(b.peers) == 1)
    a.scene.objects[0].name = "live"
    pump([a, b], lambda: sum(b.refused.values()) == 1)   # it names an object b never had
    assert not b.scene.objects

"""Loads travel by content hash: the file's bytes reach each peer once, a peer loads its own
copy (the sender's path need not exist there), and bytes that are not the announced file are
refused."""
from __future__ import annotations

import shutil

import numpy as np
import pytest

pytest.importorskip("zmq")

import openflipper as of  # noqa: E402
from openflipper.net.content import ContentStore, sha256_of_file  # noqa: E402
from test_net_instances import FAST, keys, nets, pump, start  # noqa: E402,F401  (fixtures)


def content_pair(nets, keys, tmp_path):
    a = start(nets, keys["alice"], "alice", bind="127.0.0.1:0", content=tmp_path / "store_a")
    b = start(nets, keys["bob"], "bob", connect=[a.address], content=tmp_path / "store_b")
    pump([a, b], lambda: len(a.peers) == 1 and len(b.peers) == 1)
    return a, b


def test_a_load_sends_the_file_once_and_the_peer_loads_its_copy(nets, keys, tmp_path, of_data_dir):
    source = of_data_dir / "meshes" / "bunny.off"
    mine = tmp_path / "mine" / "bunny.off"
    mine.parent.mkdir()
    shutil.copyfile(source, mine)
    a, b = content_pair(nets, keys, tmp_path)
    first = a.scene.load(mine)
    mine.unlink()                                  # gone on this machine: b must have been sent the bytes
    pump([a, b], lambda: len(b.scene.objects) == 1)
    sha, size = sha256_of_file(source)
    assert a.commands.data_sent == size
    kept = tmp_path / "store_b" / f"{sha}.off"
    assert kept.read_bytes() == source.read_bytes()
    copy = b.scene.objects[0]
    assert np.array_equal(copy.points, first.points) and np.array_equal(copy.face_indices, first.face_indices)
    assert b.scene.network.ids.of(copy) == a.scene.network.ids.of(first)
    assert b.scene.commands()[-1].params["path"] == str(kept)   # b's log replays from its own copy
    # The same content again, from another path: only the hash travels.
    again = tmp_path / "again.off"
    shutil.copyfile(source, again)
    a.scene.load(again)
    pump([a, b], lambda: len(b.scene.objects) == 2)
    assert a.commands.data_sent == size
    assert np.array_equal(b.scene.objects[1].points, first.points)
    assert not a.refused and not b.refused


def test_data_that_is_not_the_announced_file_is_refused(nets, keys, tmp_path, of_data_dir):
    a, b = content_pair(nets, keys, tmp_path)
    text = f'{{"created":[1],"op":"load","params":{{"as_type":"","force_triangles":false,"path":"/nowhere/x.off"}},"seq":1}}'
    sha, size = sha256_of_file(of_data_dir / "meshes" / "bunny.off")
    content = {"sha256": sha, "name": "x.off", "size": size}
    ids = {"1": "0123456789ab:1"}
    a.send("command", {"ids": ids, "content": content}, [text.encode(), b"OFF\n0 0 0\n"])   # other bytes
    a.send("command", {"ids": ids, "content": content}, [text.encode()])                   # never sent
    a.send("command", {"ids": ids, "content": dict(content, sha256="xyz")}, [text.encode()])  # bad header
    pump([a, b], lambda: sum(b.refused.values()) == 2)
    assert b.refused == {"?": 2} and not b.scene.objects
    assert not ContentStore(tmp_path / "store_b").has(sha, "x.off")
    a.scene.load(of_data_dir / "meshes" / "bunny.off")      # and b keeps serving
    pump([a, b], lambda: len(b.scene.objects) == 1)

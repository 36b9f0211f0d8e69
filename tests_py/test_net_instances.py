"""Instances in one process on loopback: authentication, refusals, roles, filters, view sync.

Every wait is bounded (`pump` gives up after a few seconds) and every
network is stopped by its fixture, so each test ends by itself.
"""
from __future__ import annotations

import json
import logging
import sys
import threading
import time

import numpy as np
import pytest

zmq = pytest.importorskip("zmq")

import openflipper as of  # noqa: E402
from openflipper.net import Keys  # noqa: E402
from openflipper.net.messages import Message  # noqa: E402
from openflipper.net.view_sync import camera_state  # noqa: E402

FAST = {"heartbeat_s": 0.1, "timeout_s": 0.6}


def pump(nets, until, timeout=8.0):
    """Processes every network's events until `until()` holds; fails after timeout seconds."""
    deadline = time.monotonic() + timeout
    while not until():
        if time.monotonic() > deadline:
            raise AssertionError(f"condition not met within {timeout} s")
        for n in nets:
            n.process_events(timeout=0.005)


@pytest.fixture
def keys(tmp_path):
    """alice and bob trust each other; mallory trusts alice but nobody trusts mallory."""
    alice, bob = Keys.create(tmp_path / "alice", "alice"), Keys.create(tmp_path / "bob", "bob")
    mallory = Keys.create(tmp_path / "mallory", "mallory")
    alice.trust(str(tmp_path / "bob" / "bob.key"))
    bob.trust(str(tmp_path / "alice" / "alice.key"))
    mallory.trust(str(tmp_path / "alice" / "alice.key"))
    return {"alice": alice, "bob": bob, "mallory": mallory, "dir": tmp_path}


@pytest.fixture
def nets():
    started = []
    yield started
    for n in started:
        n.stop()


def start(nets, keys, name, **kw):
    scene = of.Scene()
    net = scene.network.start(keys=keys, name=name, **{**FAST, **kw})
    nets.append(net)
    return net


def pair(nets, keys, role_a="both", role_b="both"):
    a = start(nets, keys["alice"], "alice", role=role_a, bind="127.0.0.1:0")
    b = start(nets, keys["bob"], "bob", role=role_b, connect=[a.address])
    pump([a, b], lambda: len(a.peers) == 1 and len(b.peers) == 1)
    return a, b


def raw_client(keys: Keys, server: Keys, address: str, ctx) -> "zmq.Socket":
    """A bare CURVE DEALER, to send what a well-behaved instance never would."""
    s = ctx.socket(zmq.DEALER)
    s.linger = 0
    s.curve_publickey, s.curve_secretkey, s.curve_serverkey = keys.public, keys.secret, server.public
    s.connect(address)
    return s


def next_refusal(raw, timeout=5.0) -> dict:
    """The next "refused" message the raw socket gets (hellos in between are skipped)."""
    deadline = time.monotonic() + timeout
    while raw.poll(max(1, int((deadline - time.monotonic()) * 1000))):
        header = json.loads(raw.recv_multipart()[0])
        if header["kind"] == "refused":
            return header
    raise AssertionError("no refusal came back")


def net_log(caplog) -> str:
    return "\n".join(r.getMessage() for r in caplog.records if r.name == "openflipper.net")


def test_two_instances_connect_encrypted_and_list_each_other(keys, nets):
    a, b = pair(nets, keys)
    (pa,), (pb,) = a.peers, b.peers
    assert (pa.name, pa.direction, pa.fingerprint) == ("bob", "in", keys["bob"].fingerprint)
    assert (pb.name, pb.direction, pb.fingerprint, pb.endpoint) == ("alice", "out", keys["alice"].fingerprint, a.address)
    assert a.address.startswith("tcp://127.0.0.1:")  # loopback unless told otherwise
    assert pa.instance == b.instance and pb.instance == a.instance
    with pytest.raises(RuntimeError, match="stop it first"):
        a.scene.network.start(keys=keys["alice"])
    b.disconnect(a.address)  # says bye: alice drops bob at once
    pump([a, b], lambda: a.peers == [] and b.peers == [])
    b.connect(f"alice@{a.address}")
    pump([a, b], lambda: len(a.peers) == 1 and len(b.peers) == 1)
    with pytest.raises(ValueError, match="no trusted key is named 'carol'"):
        b.connect(f"carol@{a.address}")


def test_an_untrusted_key_is_refused_before_any_message_is_read(keys, nets, caplog):
    caplog.set_level(logging.INFO, logger="openflipper.net")
    a, b = pair(nets, keys)
    intruder = start(nets, keys["mallory"], "mallory", role="both", connect=[a.address])
    ctx = zmq.Context()
    try:
        raw = raw_client(keys["mallory"], keys["alice"], a.address, ctx)
        for _ in range(5):
            raw.send_multipart(Message("hello", {"name": "m", "role": "both", "accepts": []}, "cd" * 16).frames())
        shared_b = b.share_view(b.scene.view(32, 32), follow=False)
        shared_a = a.share_view(a.scene.view(32, 32), send=False, follow=False)
        b.shared_views[0].view.camera.orbit(10)
        pump([a, b, intruder], lambda: shared_a.received > 0 and "not in the trust file" in net_log(caplog))
        time.sleep(0.3)
        pump([a, b, intruder], lambda: True)
        # alice never saw a message of mallory's: no peer, no link, nothing refused, and she keeps serving bob.
        assert [p.name for p in a.peers] == ["bob"]
        assert all(p.fingerprint != keys["mallory"].fingerprint for p in a.transport._peers.values())
        assert intruder.peers == []
        assert f"key {keys['mallory'].fingerprint} is not in the trust file" in net_log(caplog)
        assert shared_b.sent >= 1
    finally:
        ctx.destroy(linger=0)


def test_malformed_oversized_and_unknown_messages_are_refused_and_the_server_keeps_serving(keys, nets, caplog):
    caplog.set_level(logging.INFO, logger="openflipper.net")
    # The raw client sends no heartbeats: a long timeout keeps it a peer on a loaded machine.
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0", max_message_bytes=64 * 1024,
              timeout_s=10.0)
    ctx = zmq.Context()
    try:
        raw = raw_client(keys["bob"], keys["alice"], a.address, ctx)
        raw.send_multipart(Message("hello", {"name": "raw", "role": "both", "accepts": []}, "cd" * 16).frames())
        pump([a], lambda: len(a.peers) == 1)
        view = {"view": "main", "eye": [0, 0, 3], "center": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45.0,
                "near": 0.1, "far": 10.0, "orthographic": False, "ortho_half_height": 1.0, "width": 8, "height": 8}
        bad = [
            ([b"not json"], "header is not JSON"),
            ([json.dumps({"v": 1, "kind": "exec", "origin": "cd" * 16, "seq": 2, "body": {"code": "print(1)"}}).encode()],
             "unknown message kind 'exec'"),
            (Message("view", {**view, "code": "x"}, "cd" * 16, 3).frames(), "unknown field(s) code"),
            (Message("view", view, "cd" * 16, 4, [b"\0" * (70 * 1024)]).frames(), "exceeds the limit of 65536 bytes"),
            (Message("view", view, "ef" * 16, 5).frames(), "origin is not the instance"),
        ]
        replies = []
        for frames, reason in bad:
            raw.send_multipart(frames)
            replies.append(next_refusal(raw))
            assert reason in replies[-1]["body"]["reason"]
            assert reason in net_log(caplog)
        assert [r["body"]["seq"] for r in replies[1:]] == [2, 3, 4, 5]
        # A frame far above the limit: ZeroMQ drops that connection unread; the server goes on.
        raw.send_multipart([b"x" * (64 * 1024 * 5)])
        b = start(nets, keys["bob"], "bob", role="both", connect=[a.address])
        pump([a, b], lambda: "bob" in [p.name for p in a.peers])
        shared_a = a.share_view(a.scene.view(16, 16), send=False, follow=False)
        shared_b = b.share_view(b.scene.view(16, 16), follow=False)
        pump([a, b], lambda: shared_a.received >= 1)
        assert shared_b.sent >= 1
    finally:
        ctx.destroy(linger=0)


def test_role_switch_at_run_time(keys, nets):
    a, b = pair(nets, keys, role_a="server", role_b="client")
    va, vb = a.scene.view(40, 30), b.scene.view(40, 30)
    sa, sb = a.share_view(va), b.share_view(vb)
    va.camera.look_at((4, 1, 2), (0, 0, 0))
    pump([a, b], lambda: sb.followed >= 1)
    assert np.array_equal(vb.camera.view_matrix, va.camera.view_matrix)  # the client follows the server
    vb.camera.look_at((0, 5, 1), (0, 0, 0))
    for _ in range(20):
        pump([a, b], lambda: True)
        time.sleep(0.01)
    assert sa.received == 0 and sb.sent == 0  # a client sends nothing, a server takes nothing
    b.role, a.role = "both", "both"
    vb.camera.look_at((0, 6, 1), (0, 0, 0))
    pump([a, b], lambda: sa.followed >= 1)
    assert np.array_equal(va.camera.view_matrix, vb.camera.view_matrix)
    pump([a, b], lambda: {p.role for p in a.peers} == {"both"} and {p.role for p in b.peers} == {"both"})
    a.role = "client"
    with pytest.raises(ValueError, match="role must be one of"):
        a.role = "master"


def test_filters_choose_per_peer_what_is_sent_and_taken(keys, nets, tmp_path):
    carol_keys = Keys.create(tmp_path / "carol", "carol")
    carol_keys.trust(str(keys["dir"] / "alice" / "alice.key"))
    keys["alice"].trust(str(tmp_path / "carol" / "carol.key"))
    a, b = pair(nets, keys)
    c = start(nets, carol_keys, "carol", role="both", connect=[a.address])
    pump([a, b, c], lambda: len(a.peers) == 2 and len(c.peers) == 1)
    views = {n: n.scene.view(20, 20) for n in (a, b, c)}
    shared = {n: n.share_view(views[n], follow=False) for n in (a, b, c)}
    a.filter("carol", send=[])               # alice sends carol nothing
    b.filter("*", take="* -view")            # bob takes everything but views
    views[a].camera.orbit(30)
    pump([a, b, c], lambda: shared[a].sent >= 1 and b.dropped.get("view", 0) >= 1)
    time.sleep(0.2)
    pump([a, b, c], lambda: True)
    assert shared[b].received == 0 and shared[c].received == 0
    assert {p.name: p.filter.sends("view") for p in a.peers} == {"bob": True, "carol": False}
    a.filter("carol", send="view")
    b.filter("*")
    views[a].camera.orbit(30)
    pump([a, b, c], lambda: shared[b].received >= 1 and shared[c].received >= 1)


def test_view_updates_coalesce_to_the_rate_and_peers_show_as_frustums(keys, nets):
    a, b = pair(nets, keys)
    now = [100.0]
    a._clock = lambda: now[0]
    va, vb = a.scene.view(40, 30), b.scene.view(50, 30)
    sa = a.share_view(va, follow=False, max_rate=60)
    sb = b.share_view(vb, send=False, follow=False)
    for i in range(200):  # 200 camera changes within one frame time: one update
        va.camera.orbit(0.5)
        a.process_events()
    assert sa.sent == 1
    for i in range(200):  # 200 changes over 1/3 s of (fake) time: at most 60 updates a second
        now[0] += 1 / 600
        va.camera.orbit(0.5)
        a.process_events()
    assert 10 <= sa.sent - 1 <= 200 / 600 * 60 + 1
    now[0] += 1
    a.process_events()  # the newest state goes out once the frame time passed
    pump([b], lambda: sb.remote_views == {"alice:main": camera_state(va.camera)})
    assert sb.received == sa.sent - a.transport.superseded  # the rest were replaced before they left
    assert vb.overlays == ["alice:main"]
    a.stop()
    pump([b], lambda: vb.overlays == [])


def test_a_peer_view_is_drawn_as_a_frustum(keys, nets, data_dir):
    a, b = pair(nets, keys)
    mesh = b.scene.load(data_dir / "meshes" / "bunny.off")
    vb = b.scene.view(160, 120)
    vb.camera.look_at((3, 2, 4), (0, 0.1, 0))
    vb.camera.view_all()
    vb.camera.zoom(0.35)
    before = vb.snapshot()
    va = a.scene.view(40, 30)
    a.scene.load(data_dir / "meshes" / "bunny.off")
    va.camera.look_at((0.1, 0.1, 0.5), (0, 0.1, 0))
    b.share_view(vb, send=False, follow=False)
    a.share_view(va, follow=False)
    pump([a, b], lambda: vb.overlays == ["alice:main"])
    after = vb.snapshot()
    changed = np.any(after != before, axis=2)
    assert changed.sum() > 50
    cyan = (after[..., 0] < 60) & (after[..., 1] > 150) & (after[..., 2] > 170)
    assert cyan[changed].mean() > 0.5  # what changed is mostly the frustum's color
    assert mesh.n_faces == 6966


def _state_key(state: dict) -> tuple:
    return tuple(state["eye"]) + tuple(state["center"]) + tuple(state["up"])


def test_after_each_of_20_bursts_of_view_updates_the_newest_state_arrives_and_is_followed(keys, nets):
    # Bursts at an unlimited rate outrun the I/O threads (a long GIL switch interval starves them as a
    # loaded machine does): the newest state must still arrive once a burst ends, and what the peer
    # applies is a subsequence of what was sent, in order (intermediate states may be conflated).
    a, b = pair(nets, keys)
    va, vb = a.scene.view(40, 30), b.scene.view(40, 30)
    sa = a.share_view(va, follow=False, max_rate=1e9)
    sb = b.share_view(vb, send=False, follow=True)
    sent, applied = {}, []
    receive = sb.receive
    sb.receive = lambda peer, body: (applied.append(_state_key(body)), receive(peer, body))
    interval = sys.getswitchinterval()
    sys.setswitchinterval(0.05)
    try:
        for burst in range(20):
            for i in range(1000):
                va.camera.orbit(0.01)
                before = sa.sent
                a.process_events()
                if sa.sent > before:
                    sent[_state_key(camera_state(va.camera))] = len(sent)
                if burst % 2:
                    b.process_events()  # odd bursts: the peer applies while they run, even ones: after
            va.camera.look_at((1.0 + burst, 2.0, 3.0), (0.0, 0.0, 0.0))
            a.process_events()  # the update after the burst
            newest = camera_state(va.camera)
            sent[_state_key(newest)] = len(sent)
            pump([b], lambda: sb.remote_views.get("alice:main") == newest, timeout=30)
            assert camera_state(vb.camera) == newest  # followed
    finally:
        sys.setswitchinterval(interval)
    order = [sent[k] for k in applied]
    assert order == sorted(set(order))  # every state applied was sent, none twice, none out of order
    assert a.transport.superseded == sa.sent - len(applied)  # each state sent was applied or superseded


def test_a_view_shared_before_any_peer_is_ready_reaches_the_first_that_joins(keys, nets):
    # The camera does not change after share_view, and its first ticks find no peer (none yet, then bob's
    # link before his hello): it must still reach bob once he is there.
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    va = a.scene.view(40, 30)
    va.camera.look_at((1.0, 2.0, 3.0), (0.0, 0.0, 0.0))
    sa = a.share_view(va, follow=False)
    a.process_events()
    assert sa.sent == 0  # nobody to send it to
    b = start(nets, keys["bob"], "bob", role="both", connect=[a.address])
    sb = b.share_view(b.scene.view(40, 30), send=False, follow=False)
    pump([a, b], lambda: sb.remote_views.get("alice:main") == camera_state(va.camera))
    assert sa.sent == 1


def test_view_updates_waiting_for_a_busy_io_thread_conflate_to_the_newest(keys, nets):
    # Deterministic: alice's I/O thread is held inside a delivery while her camera changes 300 times;
    # the 300 updates queue behind it and only the newest one goes out when it is released.
    a = start(nets, keys["alice"], "alice", bind="127.0.0.1:0", heartbeat_s=0.2, timeout_s=60)
    b = start(nets, keys["bob"], "bob", connect=[a.address], heartbeat_s=0.2, timeout_s=60)
    pump([a, b], lambda: len(a.peers) == 1 and len(b.peers) == 1)
    va, vb = a.scene.view(40, 30), b.scene.view(40, 30)
    sa = a.share_view(va, follow=False, max_rate=1e9)
    sb = b.share_view(vb, send=False, follow=False)
    held, release = threading.Event(), threading.Event()
    deliver = a.transport._deliver

    def hold(peer, msg):
        if msg.kind == "view":
            held.set()
            release.wait(60)
        deliver(peer, msg)

    a.transport._deliver = hold
    b.send("view", {"view": "main", **camera_state(vb.camera)})
    assert held.wait(30)
    try:
        for i in range(300):
            va.camera.orbit(0.5)
            a.process_events()
    finally:
        release.set()
    newest = camera_state(va.camera)
    pump([b], lambda: sb.remote_views.get("alice:main") == newest, timeout=30)
    assert sa.sent == 300 and a.transport.superseded == 299
    assert sb.received == 1  # the newest was the only one sent, and nothing was queued after it

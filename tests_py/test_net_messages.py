"""openflipper.net without sockets: keys and trust file, the message check, filters, stable ids."""
from __future__ import annotations

import json
import os
import stat

import pytest

zmq = pytest.importorskip("zmq")

from openflipper.net import Filter, KeyFileError, Keys, MessageError, StableIds, fingerprint  # noqa: E402
from openflipper.net.messages import MAX_HEADER_BYTES, Message, decode  # noqa: E402

VIEW = {"view": "main", "eye": [0, 0, 3], "center": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45.0, "near": 0.1,
        "far": 10.0, "orthographic": False, "ortho_half_height": 1.0, "width": 64, "height": 48}
ORIGIN = "ab" * 16


def test_keys_folder_holds_a_pair_and_a_trust_file(tmp_path):
    keys = Keys.create(tmp_path / "k", "alice")
    assert stat.S_IMODE(os.stat(tmp_path / "k" / "alice.key_secret").st_mode) == 0o600
    again = Keys.load(tmp_path / "k")
    assert (again.name, again.public, again.secret) == ("alice", keys.public, keys.secret)
    assert again.trusted == {keys.public: "alice"}
    # The public file is ZeroMQ's own certificate format (read back by pyzmq, not by us).
    public, secret = zmq.auth.load_certificate(str(tmp_path / "k" / "alice.key"))
    assert public == keys.public and secret is None
    assert fingerprint(keys.public) == keys.fingerprint and len(keys.fingerprint) == 16
    with pytest.raises(KeyFileError, match="not overwriting"):
        Keys.create(tmp_path / "k", "alice")


def test_trusting_another_key_file(tmp_path):
    alice = Keys.create(tmp_path / "a", "alice")
    bob = Keys.create(tmp_path / "b", "bob")
    alice.trust(str(tmp_path / "b" / "bob.key"))
    assert Keys.load(tmp_path / "a").trusted == {alice.public: "alice", bob.public: "bob"}
    assert alice.trusted_by_fingerprint(bob.fingerprint) == bob.public


def test_a_bad_trust_file_names_file_and_line(tmp_path):
    Keys.create(tmp_path / "a", "alice")
    trust = tmp_path / "a" / "trusted.txt"
    trust.write_text(trust.read_text() + "not-a-key bob\n")
    with pytest.raises(KeyFileError, match=r"trusted\.txt:3: not a CURVE public key"):
        Keys.load(tmp_path / "a")


def test_a_folder_without_keys_says_how_to_make_them(tmp_path):
    with pytest.raises(KeyFileError, match="openflipper keys"):
        Keys.load(tmp_path / "missing")
    (tmp_path / "empty").mkdir()
    with pytest.raises(KeyFileError, match="exactly one"):
        Keys.load(tmp_path / "empty")


def _frames(header: dict, *blobs: bytes) -> list[bytes]:
    return [json.dumps(header).encode(), *blobs]


def _header(kind="view", body=None, **over):
    h = {"v": 1, "kind": kind, "origin": ORIGIN, "seq": 3, "body": VIEW if body is None else body}
    h.update(over)
    return h


def test_a_view_message_round_trips():
    msg = decode(Message("view", VIEW, ORIGIN, 5, [b"\x00\x01"]).frames())
    assert (msg.kind, msg.body, msg.origin, msg.seq, msg.blobs) == ("view", VIEW, ORIGIN, 5, [b"\x00\x01"])


@pytest.mark.parametrize("frames, reason", [
    ([], "empty message"),
    ([b"\xff\xfe"], "not JSON"),
    ([b"[1, 2]"], "exactly v, kind"),
    (_frames(_header(extra=1)), "exactly v, kind"),
    (_frames(_header(v=2)), "protocol version 2"),
    (_frames(_header(v=True)), "protocol version"),
    (_frames(_header(kind="exec")), "unknown message kind 'exec'"),
    (_frames(_header(kind="python")), "unknown message kind"),
    (_frames(_header(origin="me")), "origin"),
    (_frames(_header(seq=-1)), "seq"),
    (_frames(_header(body=[])), "body"),
    (_frames(_header(body={**VIEW, "code": "import os"})), "unknown field(s) code"),
    (_frames(_header(body={k: v for k, v in VIEW.items() if k != "eye"})), "missing field(s) eye"),
    (_frames(_header(body={**VIEW, "eye": [0, 0]})), "'eye' must be a list of 3"),
    (_frames(_header(body={**VIEW, "near": 5.0, "far": 1.0})), "'far' must exceed 'near'"),
    (_frames(_header(body={**VIEW, "fovy_deg": 0})), "fovy_deg"),
    (_frames(_header(body={**VIEW, "width": 1.5})), "'width' must be an integer"),
    (_frames(_header(body={**VIEW, "orthographic": 1})), "orthographic"),
    (_frames(_header(kind="hello", body={"name": "x", "role": "king", "accepts": []})), "'role' must be one of"),
    ([json.dumps(_header()).replace('"near": 0.1', '"near": 1e999').encode()], "'near' must be a finite number"),
    ([json.dumps(_header()).replace('"near": 0.1', '"near": NaN').encode()], "not JSON"),
    (_frames(_header(), *([b"x"] * 17)), "at most 16"),
    ([b" " * (MAX_HEADER_BYTES + 1)], "header of"),
])
def test_malformed_messages_are_refused_with_a_reason(frames, reason):
    with pytest.raises(MessageError, match=reason.replace("(", r"\(").replace(")", r"\)")):
        decode(frames)


def test_the_size_limit_counts_every_frame():
    frames = Message("view", VIEW, ORIGIN, 1, [b"\0" * 1000]).frames()
    decode(frames, max_message_bytes=2000)
    with pytest.raises(MessageError, match="exceeds the limit of 1000 bytes"):
        decode(frames, max_message_bytes=1000)


def test_filters_include_and_exclude():
    f = Filter(send="view", take="* -command.algorithm.*")
    assert f.sends("view") and not f.sends("command.load")
    assert f.takes("command.load") and f.takes("view") and not f.takes("command.algorithm.decimater.decimate")
    assert Filter(send=[]).sends("hello") and not Filter(send=[]).sends("view")  # control always passes
    with pytest.raises(ValueError, match="empty"):
        Filter(take=["-"])


def test_stable_ids_name_objects_across_scenes(scene):
    import openflipper as of

    other = of.Scene()
    a = scene.add_group("a")
    ids, other_ids = StableIds(scene), StableIds(other)
    sid = ids.of(a)
    assert ids.of(a) == sid and sid.startswith(ids.prefix + ":")
    copy = other.add_group("a-copy")
    other.add_group("padding")
    other_ids.bind(sid, copy)  # the copy was made from a message naming sid
    assert other_ids.object(sid) is copy and other_ids.of(copy) == sid
    assert ids.object(sid) is a
    with pytest.raises(ValueError, match="already"):
        other_ids.bind(f"{other_ids.prefix}:99", copy)
    with pytest.raises(ValueError, match="not a stable object id"):
        other_ids.bind("1", copy)
    other.remove(copy)
    with pytest.raises(KeyError, match="no object here"):
        other_ids.object(sid)


def test_cli_keys_makes_a_pair_and_trusts_another(tmp_path):
    import subprocess
    import sys

    def keys(*args):
        return subprocess.run([sys.executable, "-m", "openflipper", "keys", *args], capture_output=True, text=True,
                              timeout=120)

    made = keys(str(tmp_path / "a"), "--name", "alice")
    assert made.returncode == 0, made.stderr
    assert "fingerprint" in made.stdout and (tmp_path / "a" / "alice.key_secret").exists()
    assert keys(str(tmp_path / "b"), "--name", "bob").returncode == 0
    trusted = keys(str(tmp_path / "a"), "--trust", str(tmp_path / "b" / "bob.key"))
    assert trusted.returncode == 0, trusted.stderr
    assert set(Keys.load(tmp_path / "a").trusted.values()) == {"alice", "bob"}
    again = keys(str(tmp_path / "a"), "--name", "alice")
    assert again.returncode == 1 and "not overwriting" in again.stderr


def test_import_openflipper_loads_neither_zmq_nor_dask():
    import subprocess
    import sys

    code = ("import sys, openflipper as of; s = of.Scene(); "
            "assert not {'zmq', 'distributed', 'dask'} & set(sys.modules), sorted(sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]

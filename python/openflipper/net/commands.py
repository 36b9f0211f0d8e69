"""Scene commands across instances: what one records, the others replay.

Every command this scene's recorder records (loads, adds, setters, array
writes, selections, registered functions, undo/redo) goes to the peers as a
"command" message: the recorder's own JSON text in its data frame (arrays
encoded exactly; the header's 64 KiB would not hold them), and in the
header the stable ids of the objects it names or created. A receiver replays it (``_core._Replayer``:
typed parameters, calls checked against its own registry and specs, no
text run), with the objects it names paired to its copies by stable id
(the plug-ins are loaded first: the types and functions a command names come
with them, and a peer's add can arrive before this scene has used any). While
this instance's catch-up is expected or running, a command naming an object
it has never had a copy of waits for the history that brings it (catch_up.py).
Otherwise a command naming an object it has no copy of, or one its replay
refuses, is logged with the reason and counted (``net.refused``), and the
instance goes on. A load carries its file's content hash, and the file itself goes to
each peer once (content.py). What a receiver applies is recorded there too (its log replays the
remote edits), but not sent on: links form a full mesh, not a relay.

Filters see a command as ``command.<op>``, a registered function as
``command.algorithm.<plugin>.<function>``.
"""
from __future__ import annotations

import hashlib
import json
import logging
import os
import threading
from collections import deque

from .. import _core
from ..plugin_manager import plugins as _plugins
from .content import ContentStore, check_content, sha256_of_file
from .stable_ids import STABLE_ID
from .messages import MAX_HEADER_BYTES, Message, MessageError, _fields, register_kind
from .transport import Peer, log


def command_kind(op: str, label: str) -> str:
    """The kind filters match a command by."""
    return f"command.algorithm.{label}" if op == "call" else f"command.{op}"


def object_refs(j) -> set[int]:
    """Ids of the objects a command's JSON names ({"object": id} anywhere in its params and args)."""
    out: set[int] = set()
    stack = [j.get("params", {}), j.get("args", {})]
    while stack:
        v = stack.pop()
        if isinstance(v, dict):
            if set(v) == {"object"} and isinstance(v["object"], int):
                out.add(v["object"])
            else:
                stack.extend(v.values())
        elif isinstance(v, list):
            stack.extend(v)
    return out


def check_command(body: dict) -> None:
    """The "command" message's header; the command itself is checked by Command.from_json."""
    _fields(body, {"ids"}, {"content", "history", "cid"})
    if "cid" in body and not (isinstance(body["cid"], str) and STABLE_ID.match(body["cid"])):
        raise MessageError("field 'cid' must be a command id (<12 hex digits>:<seq>)")
    if "content" in body:
        check_content(body["content"])
    if "history" in body and body["history"] is not True:
        raise MessageError("field 'history' must be true when given")
    ids = body["ids"]
    if not isinstance(ids, dict) or not all(isinstance(k, str) and k.isdigit() and isinstance(v, str) and len(v) <= 64
                                            for k, v in ids.items()):
        raise MessageError("field 'ids' must map recorded ids to stable ids")


register_kind("command", check_command)


class CommandSync:
    """Sends this scene's recorded commands and replays the peers' (one replayer per peer instance)."""

    def __init__(self, net, store: ContentStore):
        self.net = net
        self.ids = net.scene.network.ids
        self.store = store
        self.data_sent = 0                    # file bytes sent to peers (each file once per peer instance)
        self._sent: dict[str, set[str]] = {}  # peer instance -> hashes it has from us
        self._loads: dict[int, dict] = {}    # seq of a load recorded here -> its content header
        self.duplicates = 0                   # commands received twice (a catch-up's history and live), skipped
        self._seen: set[str] = set()          # ids of the peers' commands applied here
        self._origin: dict[int, str] = {}     # seq here of a peer's command applied here -> its id
        self._applying_cid = ""
        self._replayers: dict[str, _core._Replayer] = {}
        self._applying_thread: int | None = None
        self._waiting: deque = deque()         # (peer, command, body) waiting for a catch-up, in arrival order
        self._waiting_from: dict[str, int] = {}  # peer instance -> how many of its commands wait
        self.max_waiting = 100_000
        self.waited = 0                        # commands that waited for a catch-up, so far
        self._subscription = net.scene.subscribe("CommandRecorded", self._recorded)

    def close(self) -> None:
        if self._subscription is not None:
            self.net.scene.unsubscribe(self._subscription)
            self._subscription = None

    def _recorded(self, event: dict) -> None:
        command = event["command"]
        if self._applying_thread == threading.get_ident():
            self._origin[command.seq] = self._applying_cid  # sent again only in a catch-up's history
            return  # a peer's command, replayed here: its sender reaches every peer itself
        self.send(command, self.net.targets("command", command_kind(command.op, command.label)))

    def send(self, command, targets: dict[str, str], history: bool = False) -> None:
        """Sends one command to the given {peer instance: link}; a load's file goes to each peer once."""
        if not targets:
            return
        text = command.to_json_text()
        j = json.loads(text)
        body = {"ids": {str(oid): self.ids.of_id(oid) for oid in object_refs(j) | set(j.get("created", []))},
                "cid": self._origin.get(command.seq) or f"{self.ids.prefix}:{command.seq}"}
        if history:
            body["history"] = True
        blobs = [text.encode("utf-8")]
        content = self._content(command.seq, j["params"]["path"]) if j.get("op") == "load" else None
        if content is None:
            self.net.transport.send(list(targets.values()), "command", body, blobs)
            return
        body["content"] = content
        sha = content["sha256"]
        need = [inst for inst in targets if sha not in self._sent.get(inst, ())]
        have = [targets[inst] for inst in targets if inst not in need]
        if have:
            self.net.transport.send(have, "command", body, blobs)
        if need:
            data = self._read(j["params"]["path"], content, room=MAX_HEADER_BYTES + len(blobs[0]))
            self.net.transport.send([targets[inst] for inst in need], "command", body,
                                    blobs + ([data] if data is not None else []))
            if data is not None:
                self.data_sent += len(data) * len(need)
                for inst in need:
                    self._sent.setdefault(inst, set()).add(sha)

    def _content(self, seq: int, path: str) -> dict | None:
        """The content header of a load (kept: a history sends it again after the file is gone)."""
        content = self._loads.get(seq)
        if content is None:
            try:
                sha, size = sha256_of_file(path)
            except OSError:
                return None  # nothing to send: a peer loads the path itself, if it can
            content = self._loads[seq] = {"sha256": sha, "name": os.path.basename(path) or "file", "size": size}
        return content

    def _read(self, path: str, content: dict, room: int) -> bytes | None:
        limit = self.net.transport.max_message_bytes - room
        if content["size"] > limit:
            log(logging.WARNING, f"{path} ({content['size']} bytes) is larger than a message may be ({limit}): "
                                 "peers that do not have it will refuse its load")
            return None
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as exc:
            log(logging.WARNING, f"cannot send {path} again ({exc.strerror}): peers that do not have it will refuse its load")
            return None
        return data if hashlib.sha256(data).hexdigest() == content["sha256"] else None  # changed meanwhile

    def parse(self, peer: Peer, msg: Message):
        """The command a message carries, or None (logged, counted) when it is not one."""
        try:
            content = msg.body.get("content")
            if len(msg.blobs) not in ((1, 2) if content is not None else (1,)):
                raise ValueError(f"a command message carries one data frame (and a load its file), "
                                 f"this one {len(msg.blobs)}")
            text = bytes(msg.blobs[0]).decode("utf-8")
            if content is not None:
                text = self._load_from_store(text, content, msg.blobs[1:])
            return _core.Command.from_json(text)
        except (ValueError, UnicodeDecodeError, OSError) as exc:
            self._refuse(peer, "?", exc)
            return None

    def _load_from_store(self, text: str, content: dict, data: list[bytes]) -> str:
        """The load command rewritten to read this instance's copy of the file (kept from data)."""
        j = json.loads(text)
        if not isinstance(j, dict) or j.get("op") != "load" or not isinstance(j.get("params"), dict):
            raise ValueError("only a load command comes with file content")
        if data:
            path = self.store.put(bytes(data[0]), content)
        elif self.store.has(content["sha256"], content["name"]):
            path = self.store.path(content["sha256"], content["name"])
        else:
            raise ValueError(f"the data of {content['name']} (sha256 {content['sha256'][:12]}) never arrived")
        j["params"]["path"] = str(path)
        return json.dumps(j)

    def _refuse(self, peer: Peer, op: str, exc: Exception) -> None:
        self.net.refused[op] = self.net.refused.get(op, 0) + 1
        log(logging.WARNING, f"command from {peer.name} refused: {type(exc).__name__}: {exc}")

    def apply(self, peer: Peer, command, body: dict) -> bool:
        """Replays one peer's command; False when it waits (see below) or is refused (logged, counted).

        While this instance's catch-up is expected or running (catch_up.brings_objects), a command
        naming an object this instance has never had a copy of waits for the history that brings it,
        and so does every later command of the same peer (its order is kept); `release` applies
        them, in the order they arrived, once the catch-up is over."""
        if self._waiting_from.get(peer.instance) or (
                self.net.catch_up.brings_objects and body.get("cid", "") not in self._seen
                and self._missing(command, body)):
            return self._wait(peer, command, body)
        return self._replay(peer, command, body)

    def _missing(self, command, body: dict) -> list[str]:
        """The stable ids a command names (not creates) that were never known here."""
        return [sid for rid, sid in body["ids"].items() if int(rid) not in command.created and not self.ids.known(sid)]

    def _wait(self, peer: Peer, command, body: dict) -> bool:
        if len(self._waiting) >= self.max_waiting:
            self._refuse(peer, command.op, ValueError(f"{self.max_waiting} commands already wait for a catch-up"))
            return False
        self._waiting.append((peer, command, body))
        self.waited += 1
        self._waiting_from[peer.instance] = self._waiting_from.get(peer.instance, 0) + 1
        return False

    @property
    def waiting(self) -> int:
        """Commands that wait for the catch-up to bring the objects they name."""
        return len(self._waiting)

    def release(self) -> int:
        """Applies the commands that waited for the catch-up, in the order they arrived; returns how many.

        One that still names an object this instance has no copy of is refused now."""
        applied = 0
        while self._waiting:
            peer, command, body = self._waiting.popleft()
            self._waiting_from[peer.instance] -= 1
            if not self._waiting_from[peer.instance]:
                del self._waiting_from[peer.instance]
            applied += self._replay(peer, command, body)
        return applied

    def _replay(self, peer: Peer, command, body: dict) -> bool:
        cid = body.get("cid", "")
        if cid in self._seen:
            self.duplicates += 1
            return False
        try:
            # The data types and functions a command names come with the plug-ins, which load on
            # first use: a peer's add can arrive before this scene has used any of them.
            _plugins.ensure_loaded()
            replayer = self._replayers.get(peer.instance)
            if replayer is None:
                replayer = self._replayers[peer.instance] = _core._Replayer(self.net.scene)
            for rid, sid in body["ids"].items():
                if int(rid) in command.created:
                    continue
                try:
                    local = self.ids.object(sid)
                except KeyError:
                    raise ValueError(f"it names {sid}, of which this instance has no copy") from None
                replayer.bind(int(rid), local.id)
            self._applying_thread, self._applying_cid = threading.get_ident(), cid
            try:
                replayer.run(command)
            finally:
                self._applying_thread = None
            for rid in command.created:
                sid = body["ids"].get(str(rid))
                if sid is not None:
                    self.ids.bind(sid, self.net.scene.object(replayer.mapping[rid]))
            if cid:
                self._seen.add(cid)
            return True
        except Exception as exc:  # a refused command is reported, never fatal
            self._refuse(peer, command.op, exc)
            return False

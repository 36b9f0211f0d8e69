"""Scene commands across instances: what one records, the others replay.

Every command this scene's recorder records (loads, adds, setters, array
writes, selections, registered functions, undo/redo) goes to the peers as a
"command" message: the recorder's own JSON text in its data frame (arrays
encoded exactly; the header's 64 KiB would not hold them), and in the
header the stable ids of the objects it names or created. A receiver replays it (``_core._Replayer``:
typed parameters, calls checked against its own registry and specs, no
text run), with the objects it names paired to its copies by stable id; a
command naming an object it has no copy of, or one its replay refuses, is
logged with the reason and counted (``net.refused``), and the instance goes
on. What a receiver applies is recorded there too (its log replays the
remote edits), but not sent on: links form a full mesh, not a relay.

Filters see a command as ``command.<op>``, a registered function as
``command.algorithm.<plugin>.<function>``.
"""
from __future__ import annotations

import json
import logging
import threading

from .. import _core
from .messages import Message, MessageError, _fields, register_kind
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
    _fields(body, {"ids"})
    ids = body["ids"]
    if not isinstance(ids, dict) or not all(isinstance(k, str) and k.isdigit() and isinstance(v, str) and len(v) <= 64
                                            for k, v in ids.items()):
        raise MessageError("field 'ids' must map recorded ids to stable ids")


register_kind("command", check_command)


class CommandSync:
    """Sends this scene's recorded commands and replays the peers' (one replayer per peer instance)."""

    def __init__(self, net):
        self.net = net
        self.ids = net.scene.network.ids
        self._replayers: dict[str, _core._Replayer] = {}
        self._applying_thread: int | None = None
        self._subscription = net.scene.subscribe("CommandRecorded", self._recorded)

    def close(self) -> None:
        if self._subscription is not None:
            self.net.scene.unsubscribe(self._subscription)
            self._subscription = None

    def _recorded(self, event: dict) -> None:
        if self._applying_thread == threading.get_ident():
            return  # a peer's command, replayed here: its sender reaches every peer itself
        command = event["command"]
        text = command.to_json_text()
        j = json.loads(text)
        ids = {str(oid): self.ids.of_id(oid) for oid in object_refs(j) | set(j.get("created", []))}
        self.net.send("command", {"ids": ids}, [text.encode("utf-8")],
                      filter_kind=command_kind(command.op, command.label))

    def parse(self, peer: Peer, msg: Message):
        """The command a message carries, or None (logged, counted) when it is not one."""
        try:
            if len(msg.blobs) != 1:
                raise ValueError(f"a command message carries one data frame, this one {len(msg.blobs)}")
            return _core.Command.from_json(bytes(msg.blobs[0]).decode("utf-8"))
        except (ValueError, UnicodeDecodeError) as exc:
            self._refuse(peer, "?", exc)
            return None

    def _refuse(self, peer: Peer, op: str, exc: Exception) -> None:
        self.net.refused[op] = self.net.refused.get(op, 0) + 1
        log(logging.WARNING, f"command from {peer.name} refused: {type(exc).__name__}: {exc}")

    def apply(self, peer: Peer, command, body: dict) -> bool:
        """Replays one peer's command; False (logged, counted) when it is refused."""
        try:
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
            self._applying_thread = threading.get_ident()
            try:
                replayer.run(command)
            finally:
                self._applying_thread = None
            for rid in command.created:
                sid = body["ids"].get(str(rid))
                if sid is not None:
                    self.ids.bind(sid, self.net.scene.object(replayer.mapping[rid]))
            return True
        except Exception as exc:  # a refused command is reported, never fatal
            self._refuse(peer, command.op, exc)
            return False

"""Catch-up: a (re)started instance takes the history of the first instance it dials.

When a link it dialed says hello for the first time, an instance that takes
scene messages (role "client" or "both", ``catch_up=True``) asks that peer
for its history ("catch_up"). The peer answers with every command its
recorder holds (its own and those it applied from others, each with the id
it had where it was first recorded), filtered by its send filter for the
asker, then "caught_up". Live commands that arrive meanwhile, from any peer,
are held and applied after the history; CommandSync skips the ones the
history already held (by command id), so nothing is applied twice.

One source is enough: links form a full mesh, so the first instance dialed
has applied every command the others sent it. A source that leaves before it
is done ends the catch-up with what arrived.
"""
from __future__ import annotations

import logging

from .commands import command_kind
from .messages import Message, _fields, _integer, register_kind
from .transport import Peer, log


def _check_catch_up(body: dict) -> None:
    _fields(body, set())


def _check_caught_up(body: dict) -> None:
    _fields(body, {"commands"})
    _integer(body, "commands", 0, 2**63 - 1)


register_kind("catch_up", _check_catch_up)
register_kind("caught_up", _check_caught_up)


class CatchUp:
    def __init__(self, net, enabled: bool):
        self.net = net
        self.enabled = enabled
        self.source: str | None = None   # the peer instance being caught up from
        self.done = False
        self.history = 0                 # commands the source said it sent
        self._held: list[tuple[Peer, Message]] = []

    @property
    def active(self) -> bool:
        return self.source is not None

    def joined(self, peer: Peer) -> None:
        """A peer said hello for the first time: the first one dialed is asked for its history."""
        if not self.enabled or self.done or self.active or peer.direction != "out" or self.net.role == "server":
            return
        self.source = peer.instance
        self.net.transport.send([peer.link], "catch_up", {})

    def answer(self, peer: Peer) -> None:
        """Sends this instance's history to a peer that asked (none from a client, which sends nothing)."""
        sent = 0
        if self.net.role != "client":
            flt = self.net._filter_of(peer)
            for command in self.net.scene.commands():
                if flt.sends(command_kind(command.op, command.label)):
                    self.net.commands.send(command, {peer.instance: peer.link}, history=True)
                    sent += 1
        self.net.transport.send([peer.link], "caught_up", {"commands": sent})
        log(logging.INFO, f"sent {peer.describe()} the history: {sent} commands")

    def holds(self, peer: Peer, msg: Message) -> bool:
        """True when a command waits for the catch-up to end (all but the source's history)."""
        if self.active and not (msg.body.get("history") and peer.instance == self.source):
            self._held.append((peer, msg))
            return True
        return False

    def finish(self, peer: Peer, body: dict | None) -> int:
        """The source is done (body: its caught_up) or gone (None); applies what was held."""
        if peer.instance != self.source:
            return 0
        self.source, self.done = None, True
        self.history = body["commands"] if body else 0
        log(logging.INFO, f"caught up from {peer.describe()}" + ("" if body else " (it left before the end)"))
        held, self._held = self._held, []
        return sum(self.net._apply(p, m) for p, m in held)


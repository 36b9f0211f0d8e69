"""Catch-up: a (re)started instance takes the history of the first instance it dials.

When a link it dialed says hello for the first time, an instance that takes
scene messages (role "client" or "both", ``catch_up=True``) asks that peer
for its history ("catch_up"). The peer answers with every command its
recorder holds (its own and those it applied from others, each with the id
it had where it was first recorded), filtered by its send filter for the
asker, then "caught_up". Live commands that arrive meanwhile, from any peer,
are held and applied after the history; CommandSync skips the ones the
history already held (by command id), so nothing is applied twice.

A peer that dialed this instance can send commands before the catch-up
begins (a restarted instance is dialed again by the others as soon as it
listens, before the instance it dials has answered). Those that name an
object this instance has never had a copy of wait (CommandSync.apply) until
the catch-up is over, as do the same peer's later ones; then they are
applied in the order they arrived (or refused, if the object still is not
here). An instance that dials expects a catch-up for ``wait_s`` (30 s); if
none has begun by then, what waited is applied (or refused) then.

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
        self.wait_s = 30.0               # how long a dialing instance expects a catch-up to start
        self._dialed_at: float | None = None
        self._held: list[tuple[Peer, Message]] = []

    @property
    def active(self) -> bool:
        return self.source is not None

    def dialed(self) -> None:
        """This instance dials a peer: a catch-up is expected (the first link dialed to say hello)."""
        if self._dialed_at is None:
            self._dialed_at = self.net._clock()

    @property
    def brings_objects(self) -> bool:
        """True while a catch-up runs, or is expected: this instance dialed a peer less than wait_s
        ago and has not caught up yet. Meanwhile a peer that dialed this instance may already send
        commands about objects only the history brings; they wait for it (CommandSync.apply)."""
        if self.active:
            return True
        return (self.enabled and not self.done and self.net.role != "server" and self._dialed_at is not None
                and self.net._clock() - self._dialed_at < self.wait_s)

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
        # First what waited since before the catch-up began (for objects the history brought), then
        # what was held while it ran: each peer's commands in the order they arrived.
        return self.net.commands.release() + sum(self.net._apply(p, m) for p, m in held)


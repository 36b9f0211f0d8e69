"""Per-peer filters: which message kinds this instance sends to a peer and takes from it.

A filter side is a list of shell-style patterns over message kinds
(``view``, ``command.load``, ``command.algorithm.decimater.decimate``...);
a pattern starting with ``-`` excludes. A kind passes when some include
pattern matches and no exclude pattern does:

    Filter(send="view")                          # views only
    Filter(take="* -command.algorithm.*")        # everything but algorithms
    Filter(send=[], take="*")                    # listen only

Control messages (hello, bye, refused) always pass.
"""
from __future__ import annotations

from dataclasses import dataclass
from fnmatch import fnmatchcase
from typing import Iterable

from .messages import CONTROL_KINDS

Patterns = str | Iterable[str] | None


def _parse(patterns: Patterns) -> tuple[str, ...]:
    if patterns is None:
        return ("*",)
    if isinstance(patterns, str):
        patterns = patterns.replace(",", " ").split()
    out = tuple(p.strip() for p in patterns if p.strip())
    for p in out:
        if p in ("-", "") or any(c.isspace() for c in p):
            raise ValueError(f"filter pattern {p!r} is empty")
    return out


def _passes(patterns: tuple[str, ...], kind: str) -> bool:
    if kind in CONTROL_KINDS:
        return True
    included = any(fnmatchcase(kind, p) for p in patterns if not p.startswith("-"))
    return included and not any(fnmatchcase(kind, p[1:]) for p in patterns if p.startswith("-"))


@dataclass(frozen=True)
class Filter:
    send: tuple[str, ...] = ("*",)
    take: tuple[str, ...] = ("*",)

    def __init__(self, send: Patterns = None, take: Patterns = None):
        object.__setattr__(self, "send", _parse(send))
        object.__setattr__(self, "take", _parse(take))

    def sends(self, kind: str) -> bool:
        return _passes(self.send, kind)

    def takes(self, kind: str) -> bool:
        return _passes(self.take, kind)

    def __repr__(self) -> str:
        return f"Filter(send={' '.join(self.send)!r}, take={' '.join(self.take)!r})"


class FilterRules:
    """Filters by peer: a peer's name, instance id or key fingerprint, or "*" for every peer.

    The most specific rule wins (instance id, then fingerprint, then name, then "*")."""

    def __init__(self) -> None:
        self._rules: dict[str, Filter] = {"*": Filter()}

    def set(self, peer: str, flt: Filter) -> None:
        self._rules[peer] = flt

    def clear(self, peer: str) -> None:
        if peer == "*":
            self._rules["*"] = Filter()
        else:
            self._rules.pop(peer, None)

    def for_peer(self, instance: str, fingerprint: str, name: str) -> Filter:
        for key in (instance, fingerprint, name):
            if key and key in self._rules:
                return self._rules[key]
        return self._rules["*"]

    def items(self) -> dict[str, Filter]:
        return dict(self._rules)

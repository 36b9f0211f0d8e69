"""The wire format: what a message is, its size limits, and the check of every message received.

A message is one ZeroMQ multipart message: a JSON header frame, then up to
``MAX_BLOBS`` binary frames the header refers to by index (array bytes).
The header is an object

    {"v": 1, "kind": "view", "origin": "<32 hex digits>", "seq": 17, "body": {...}}

``origin`` is the sending instance's id, ``seq`` its message counter, and
``body`` is checked by the validator registered for ``kind``: an unknown
kind, a missing or extra field, a value of the wrong type or out of range
is refused. Nothing received is ever executed, unpickled or evaluated.

Limits (documented, enforced on receipt; a refused message is logged with
its reason and the instance keeps serving):

- ``MAX_HEADER_BYTES`` (64 KiB) for the JSON header;
- ``max_message_bytes`` (default ``MAX_MESSAGE_BYTES``, 16 MiB) for all
  frames together;
- ZeroMQ itself drops a connection that sends a single frame larger than
  ``HARD_LIMIT_FACTOR`` times that limit before reading it into memory.
"""
from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from typing import Callable

VERSION = 1
MAX_HEADER_BYTES = 64 * 1024
MAX_MESSAGE_BYTES = 16 * 1024 * 1024
HARD_LIMIT_FACTOR = 4
MAX_BLOBS = 16
ROLES = ("server", "client", "both")
_HEX_ID = re.compile(r"^[0-9a-f]{32}$")


class MessageError(ValueError):
    """A message refused on receipt; the text is the logged reason."""


@dataclass
class Message:
    kind: str
    body: dict
    origin: str = ""
    seq: int = 0
    blobs: list[bytes] = field(default_factory=list)

    def frames(self) -> list[bytes]:
        header = {"v": VERSION, "kind": self.kind, "origin": self.origin, "seq": self.seq, "body": self.body}
        return [json.dumps(header, separators=(",", ":"), allow_nan=False).encode("utf-8"), *self.blobs]


# -- body validators --------------------------------------------------------

def _text(body: dict, name: str, max_len: int = 256) -> str:
    v = body.get(name)
    if not isinstance(v, str) or len(v) > max_len:
        raise MessageError(f"field '{name}' must be a string of at most {max_len} characters")
    return v


def _number(body: dict, name: str, low: float = -math.inf, high: float = math.inf, open_low: bool = False) -> float:
    v = body.get(name)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise MessageError(f"field '{name}' must be a finite number")
    if v < low or v > high or (open_low and v == low):
        raise MessageError(f"field '{name}' = {v} is outside {'(' if open_low else '['}{low}, {high}]")
    return float(v)


def _integer(body: dict, name: str, low: int, high: int, optional: bool = False) -> int | None:
    v = body.get(name)
    if v is None and optional:
        return None
    if isinstance(v, bool) or not isinstance(v, int) or not low <= v <= high:
        raise MessageError(f"field '{name}' must be an integer in [{low}, {high}]")
    return v


def _vec3(body: dict, name: str) -> list[float]:
    v = body.get(name)
    if not isinstance(v, list) or len(v) != 3:
        raise MessageError(f"field '{name}' must be a list of 3 numbers")
    return [_number({"x": x}, "x") for x in v]


def _fields(body: dict, required: set[str], optional: set[str] = frozenset()) -> None:
    missing = required - body.keys()
    extra = body.keys() - required - optional
    if missing:
        raise MessageError(f"missing field(s) {', '.join(sorted(missing))}")
    if extra:
        raise MessageError(f"unknown field(s) {', '.join(sorted(extra))}")


def _check_hello(body: dict) -> None:
    _fields(body, {"name", "role", "accepts"}, {"port"})
    _text(body, "name", 64)
    if body["role"] not in ROLES:
        raise MessageError(f"field 'role' must be one of {', '.join(ROLES)}")
    if not isinstance(body["accepts"], list) or not all(isinstance(k, str) and len(k) <= 64 for k in body["accepts"]):
        raise MessageError("field 'accepts' must be a list of message kinds")
    _integer(body, "port", 0, 65535, optional=True)


def _check_bye(body: dict) -> None:
    _fields(body, set())


def _check_refused(body: dict) -> None:
    _fields(body, {"seq", "kind", "reason"})
    _integer(body, "seq", 0, 2**63 - 1)
    _text(body, "kind", 64)
    _text(body, "reason", 1000)


def _check_view(body: dict) -> None:
    _fields(body, {"view", "eye", "center", "up", "fovy_deg", "near", "far", "orthographic", "ortho_half_height",
                   "width", "height"})
    _text(body, "view", 64)
    for name in ("eye", "center", "up"):
        _vec3(body, name)
    _number(body, "fovy_deg", 0.0, 179.999, open_low=True)
    near = _number(body, "near", 0.0, open_low=True)
    if _number(body, "far", 0.0, open_low=True) <= near:
        raise MessageError("field 'far' must exceed 'near'")
    if not isinstance(body["orthographic"], bool):
        raise MessageError("field 'orthographic' must be true or false")
    _number(body, "ortho_half_height", 0.0, open_low=True)
    _integer(body, "width", 1, 65536)
    _integer(body, "height", 1, 65536)


# Control kinds are handled by the transport and pass every filter.
CONTROL_KINDS = ("hello", "bye", "refused")
VALIDATORS: dict[str, Callable[[dict], None]] = {
    "hello": _check_hello,
    "bye": _check_bye,
    "refused": _check_refused,
    "view": _check_view,
}


def register_kind(kind: str, validator: Callable[[dict], None]) -> None:
    """Adds a message kind; validator(body) raises MessageError for a body it refuses."""
    if not re.fullmatch(r"[a-z][a-z0-9_.]{0,63}", kind):
        raise ValueError(f"message kind {kind!r}: lower-case letters, digits, '_' and '.'")
    VALIDATORS[kind] = validator


def decode(frames: list[bytes], max_message_bytes: int = MAX_MESSAGE_BYTES) -> Message:
    """The message in frames, checked; raises MessageError with the reason otherwise."""
    if not frames:
        raise MessageError("empty message")
    size = sum(len(f) for f in frames)
    if size > max_message_bytes:
        raise MessageError(f"message of {size} bytes exceeds the limit of {max_message_bytes} bytes")
    if len(frames) - 1 > MAX_BLOBS:
        raise MessageError(f"message has {len(frames) - 1} data frames, at most {MAX_BLOBS} are allowed")
    if len(frames[0]) > MAX_HEADER_BYTES:
        raise MessageError(f"header of {len(frames[0])} bytes exceeds the limit of {MAX_HEADER_BYTES} bytes")
    try:
        header = json.loads(bytes(frames[0]).decode("utf-8"), parse_constant=_no_constant)
    except (UnicodeDecodeError, ValueError) as exc:
        raise MessageError(f"header is not JSON: {exc}") from None
    if not isinstance(header, dict) or set(header) != {"v", "kind", "origin", "seq", "body"}:
        raise MessageError("header must be an object with exactly v, kind, origin, seq, body")
    if type(header["v"]) is not int or header["v"] != VERSION:
        raise MessageError(f"protocol version {header['v']!r} (this instance speaks {VERSION})")
    kind = header["kind"]
    if not isinstance(kind, str) or kind not in VALIDATORS:
        raise MessageError(f"unknown message kind {str(kind)[:64]!r}")
    if not isinstance(header["origin"], str) or not _HEX_ID.match(header["origin"]):
        raise MessageError("field 'origin' must be 32 hex digits")
    seq = header["seq"]
    if isinstance(seq, bool) or not isinstance(seq, int) or not 0 <= seq < 2**63:
        raise MessageError("field 'seq' must be a non-negative integer")
    if not isinstance(header["body"], dict):
        raise MessageError("field 'body' must be an object")
    try:
        VALIDATORS[kind](header["body"])
    except MessageError as exc:
        raise MessageError(f"{kind}: {exc}") from None
    return Message(kind, header["body"], header["origin"], seq, [bytes(f) for f in frames[1:]])


def _no_constant(name: str):
    raise ValueError(f"{name} is not a finite number")

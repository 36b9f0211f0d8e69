"""Loads by content hash: a loaded file's bytes go to each peer once, and peers load their copy.

A "load" command names a path on the sender's machine, which a peer may not
have. The sender hashes the file (SHA-256) when the load is recorded and sends
the command with ``{"content": {"sha256", "name", "size"}}`` in its header;
the file's bytes go along as a second data frame only to a peer instance that
has not had that hash from this instance before. A receiver checks the bytes
against the hash, keeps them in its content folder as ``<sha256><suffix>``
(the suffix tells the readers the format) and replays the load from there.
Only the named file travels (an OBJ's .mtl or textures do not); a file larger
than the message limit is not sent, and its load is refused by the peer.
"""
from __future__ import annotations

import hashlib
import os
import re
import tempfile
from pathlib import Path

from .messages import MessageError

_SHA = re.compile(r"^[0-9a-f]{64}$")
_SUFFIX = re.compile(r"^(\.[A-Za-z0-9_]{1,12}){1,2}$")


def default_folder() -> Path:
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "openflipper" / "content"


def sha256_of_file(path: str | os.PathLike) -> tuple[str, int]:
    h, size = hashlib.sha256(), 0
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
            size += len(chunk)
    return h.hexdigest(), size


def suffix_of(name: str) -> str:
    """The file's format suffix (".off", ".ply.gz"), or "" when it has none we would write."""
    suffixes = "".join(Path(name).suffixes[-2:]).lower()
    return suffixes if _SUFFIX.match(suffixes) else Path(name).suffix.lower() if _SUFFIX.match(Path(name).suffix) else ""


def check_content(content) -> None:
    """The "content" field of a command message's header."""
    if not isinstance(content, dict) or set(content) != {"sha256", "name", "size"}:
        raise MessageError("field 'content' must be an object with exactly sha256, name, size")
    if not isinstance(content["sha256"], str) or not _SHA.match(content["sha256"]):
        raise MessageError("content sha256 must be 64 lower-case hex digits")
    if not isinstance(content["name"], str) or not 0 < len(content["name"]) <= 255:
        raise MessageError("content name must be a file name of 1 to 255 characters")
    size = content["size"]
    if isinstance(size, bool) or not isinstance(size, int) or size < 0:
        raise MessageError("content size must be a non-negative integer")


class ContentStore:
    """Files by content hash in one folder; writes are atomic."""

    def __init__(self, folder: str | os.PathLike | None = None):
        self.folder = Path(folder) if folder is not None else default_folder()

    def path(self, sha256: str, name: str) -> Path:
        return self.folder / f"{sha256}{suffix_of(name)}"

    def has(self, sha256: str, name: str) -> bool:
        return self.path(sha256, name).is_file()

    def put(self, data: bytes, content: dict) -> Path:
        """Keeps data under its hash; raises ValueError when the bytes are not the ones announced."""
        sha = hashlib.sha256(data).hexdigest()
        if sha != content["sha256"] or len(data) != content["size"]:
            raise ValueError(f"the data sent for {content['name']} ({len(data)} bytes, sha256 {sha[:12]}) is not "
                             f"the file announced ({content['size']} bytes, sha256 {content['sha256'][:12]})")
        target = self.path(sha, content["name"])
        if target.is_file():
            return target
        self.folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=self.folder, prefix=".part-")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.replace(tmp, target)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return target

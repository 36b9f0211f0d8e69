"""CURVE key pairs and the trust file: who may talk to this instance.

    openflipper keys ~/.openflipper/keys                 # alice.key, alice.key_secret, trusted.txt
    openflipper keys ~/.openflipper/keys --trust bob.key # let bob's instances in

A key folder holds one key pair in ZeroMQ's certificate format
(``NAME.key``, public; ``NAME.key_secret``, readable by the owner only)
and ``trusted.txt``: one trusted public key per line, ``<z85 key> <name>``;
lines starting with ``#`` are comments. The folder's own public key is trusted when the folder is
made, so instances sharing a folder trust each other.

Every link is encrypted and authenticated with these keys (CURVE). A server
refuses, in ZeroMQ's authentication handshake (ZAP), any peer whose public
key is not in its trust file, before that peer's first message is read; a
client only connects to servers whose key it trusts.
"""
from __future__ import annotations

import hashlib
import os
import re
import tempfile
from pathlib import Path

import zmq
import zmq.auth

TRUST_FILE = "trusted.txt"
_Z85_KEY = re.compile(rb"^[0-9a-zA-Z.\-:+=^!/*?&<>()\[\]{}@%$#]{40}$")


class KeyFileError(ValueError):
    """A key folder, key file or trust file that cannot be used (names the file)."""


def fingerprint(public_key: bytes | str) -> str:
    """A short, printable identity of a public key: the first 16 hex digits of its SHA-256."""
    key = public_key.encode("ascii") if isinstance(public_key, str) else public_key
    return hashlib.sha256(zmq.utils.z85.decode(key)).hexdigest()[:16]


def check_key(key: bytes | str, where: str) -> bytes:
    """A z85 CURVE public key as bytes; raises KeyFileError naming `where` otherwise."""
    raw = key.encode("ascii", "replace") if isinstance(key, str) else bytes(key)
    if not _Z85_KEY.match(raw):
        raise KeyFileError(f"{where}: not a CURVE public key (40 z85 characters): {raw[:48]!r}")
    return raw


def _write_atomic(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def read_trust_file(path: Path) -> dict[bytes, str]:
    """Trusted public key -> name; raises KeyFileError naming the file and line of a bad entry."""
    trusted: dict[bytes, str] = {}
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):  # whole-line comments only: '#' is a z85 digit
            continue
        key, _, name = line.partition(" ")
        trusted[check_key(key, f"{path}:{number}")] = name.strip() or fingerprint(key)
    return trusted


class Keys:
    """This instance's key pair and the public keys it trusts."""

    def __init__(self, name: str, public: bytes, secret: bytes, trusted: dict[bytes, str], folder: Path | None = None):
        self.name, self.public, self.secret = name, public, secret
        self.trusted = dict(trusted)
        self.folder = folder

    @property
    def fingerprint(self) -> str:
        return fingerprint(self.public)

    @classmethod
    def create(cls, folder: str | os.PathLike, name: str = "openflipper") -> "Keys":
        """Makes a key pair in folder (refuses to overwrite one) and a trust file trusting it."""
        folder = Path(folder)
        if not re.fullmatch(r"[A-Za-z0-9_.-]{1,64}", name):
            raise KeyFileError(f"key name {name!r}: use letters, digits, '_', '.', '-' (at most 64)")
        folder.mkdir(parents=True, exist_ok=True)
        os.chmod(folder, 0o700)
        if (folder / f"{name}.key_secret").exists():
            raise KeyFileError(f"{folder / (name + '.key_secret')} exists; not overwriting a key pair")
        public_file, secret_file = zmq.auth.create_certificates(str(folder), name)
        os.chmod(secret_file, 0o600)
        trust = folder / TRUST_FILE
        trusted = read_trust_file(trust) if trust.exists() else {}
        keys = cls.load(folder, name, trust_file=None)
        keys.trusted = {**trusted, keys.public: name}
        keys.save_trust()
        return keys

    @classmethod
    def load(cls, folder: str | os.PathLike, name: str | None = None, trust_file: str | os.PathLike | None = "") -> "Keys":
        """Reads folder's key pair (the only one there, or `name`) and its trust file."""
        folder = Path(folder)
        if not folder.is_dir():
            raise KeyFileError(f"{folder}: no key folder (make one with `openflipper keys {folder}`)")
        if name is None:
            secrets = sorted(folder.glob("*.key_secret"))
            if len(secrets) != 1:
                found = ", ".join(p.name for p in secrets) or "none"
                raise KeyFileError(f"{folder}: needs exactly one *.key_secret when no name is given (found: {found})")
            name = secrets[0].name[: -len(".key_secret")]
        secret_file = folder / f"{name}.key_secret"
        try:
            public, secret = zmq.auth.load_certificate(str(secret_file))
        except (OSError, ValueError) as exc:
            raise KeyFileError(f"{secret_file}: cannot read the key pair: {exc}") from None
        if not secret:
            raise KeyFileError(f"{secret_file}: holds no secret key")
        trust = folder / TRUST_FILE if trust_file == "" else (None if trust_file is None else Path(trust_file))
        trusted = read_trust_file(trust) if trust is not None and trust.exists() else {}
        return cls(name, check_key(public, str(secret_file)), secret, trusted, folder)

    def trust(self, public: bytes | str, name: str | None = None, save: bool = True) -> None:
        """Adds a public key (or the key in a `.key` file's path) to the trusted ones."""
        if isinstance(public, (str, os.PathLike)) and os.path.isfile(public):
            path = str(public)
            key, _secret = zmq.auth.load_certificate(path)
            public, name = key, name or Path(path).stem
        key = check_key(public, "trusted key")
        self.trusted[key] = name or fingerprint(key)
        if save:
            self.save_trust()

    def save_trust(self) -> None:
        if self.folder is None:
            raise KeyFileError("these keys have no folder to save a trust file in")
        lines = ["# public keys this instance accepts: <z85 key> <name>"]
        lines += [f"{k.decode('ascii')} {n}" for k, n in sorted(self.trusted.items(), key=lambda kv: kv[1])]
        _write_atomic(self.folder / TRUST_FILE, "\n".join(lines) + "\n")

    def trusted_by_fingerprint(self, fp: str) -> bytes | None:
        for key in self.trusted:
            if fingerprint(key) == fp:
                return key
        return None

    def __repr__(self) -> str:
        return f"<openflipper.net.Keys {self.name} {self.fingerprint}, {len(self.trusted)} trusted>"


def as_keys(keys) -> Keys:
    """Keys, or a key folder's path, or None for ~/.openflipper/keys."""
    if isinstance(keys, Keys):
        return keys
    if keys is None:
        keys = Path.home() / ".openflipper" / "keys"
    return Keys.load(Path(keys).expanduser())

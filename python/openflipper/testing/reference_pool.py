"""A folder of accepted reference images: several per case, any one may match.

Layout: ``<root>/<case name>/<n>.png``. Different GL drivers (llvmpipe here,
a vendor driver on a GPU) rasterize slightly differently; each accepted
variant joins the pool instead of widening the thresholds for everyone.
"""
from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path

import numpy as np

_NAME = re.compile(r"^[A-Za-z0-9_.\-]+(/[A-Za-z0-9_.\-]+)*$")


def check_case_name(name: str) -> str:
    if not isinstance(name, str) or not _NAME.match(name) or any(part in (".", "..") for part in name.split("/")):
        raise ValueError(f"reference case name {name!r} must be '/'-separated parts of letters, digits, '_', '-', '.'")
    return name


def write_png_atomic(path: Path, image: np.ndarray) -> Path:
    """Writes a PNG through a temporary file and a rename, so a crash never leaves half a reference."""
    from openflipper import write_png

    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".png", prefix=".tmp-", dir=path.parent)
    os.close(fd)
    try:
        write_png(tmp, np.ascontiguousarray(image))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


class ReferencePool:
    """The accepted references under ``root``."""

    def __init__(self, root: str | os.PathLike):
        self.root = Path(root)

    def folder(self, name: str) -> Path:
        return self.root / check_case_name(name)

    def references(self, name: str) -> list[Path]:
        folder = self.folder(name)
        if not folder.is_dir():
            return []
        return sorted((p for p in folder.glob("*.png") if not p.name.startswith(".")), key=_index)

    def accept(self, name: str, image: np.ndarray) -> Path:
        """Adds ``image`` as one more accepted reference of ``name``; returns its path."""
        taken = [_index(p) for p in self.references(name)]
        return write_png_atomic(self.folder(name) / f"{max(taken, default=-1) + 1}.png", image)

    def replace(self, name: str, image: np.ndarray) -> Path:
        """Makes ``image`` the only reference of ``name``; the old ones go only once the new one is written."""
        old = self.references(name)
        new = self.accept(name, image)
        for p in old:
            p.unlink()
        return new.rename(new.with_name("0.png")) if new.name != "0.png" else new

    def __repr__(self) -> str:
        return f"ReferencePool({str(self.root)!r})"


def _index(path: Path) -> int:
    return int(path.stem) if path.stem.isdigit() else 1 << 30

"""The built-in sample mesh (Spot, by Keenan Crane, public domain)."""
from __future__ import annotations

from pathlib import Path


def sample_path(name: str = "spot") -> str:
    """Path of a bundled sample mesh; only "spot" ships with the package."""
    if name != "spot":
        raise ValueError(f"unknown sample {name!r}; available: 'spot'")
    return str(Path(__file__).with_name("data") / "spot_triangulated.obj")

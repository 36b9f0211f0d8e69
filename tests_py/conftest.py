"""Shared fixtures: the data folder beside the repository, fresh scenes."""
from __future__ import annotations

from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="session")
def data_dir() -> Path:
    assert DATA.is_dir(), f"test data not found at {DATA} (../shared/data beside the repository)"
    return DATA


@pytest.fixture
def scene():
    import openflipper as of

    return of.Scene()

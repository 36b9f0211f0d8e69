"""Shared fixtures: the data folder beside the repository, fresh scenes.

The data folder comes from the openflipper pytest plug-in (ini key
of_data_dir = ../shared/data in pyproject.toml; --of-data-dir overrides it).
"""
from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def data_dir(of_data_dir) -> Path:
    return of_data_dir


@pytest.fixture
def scene():
    import openflipper as of

    return of.Scene()

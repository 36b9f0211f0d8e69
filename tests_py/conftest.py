"""Shared fixtures: the data folder beside the repository, fresh scenes.

The data folder comes from the openflipper pytest plug-in (ini key
of_data_dir = ../shared/data in pyproject.toml; --of-data-dir overrides it).
"""
from __future__ import annotations

import gc

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def data_dir(of_data_dir) -> Path:
    return of_data_dir


@pytest.fixture
def scene():
    import openflipper as of

    return of.Scene()


@pytest.fixture(autouse=True)
def _collect_garbage_on_the_main_thread():
    """Collects each test's garbage on the main thread after it. Without this, the cyclic garbage of one test
    (scenes, views) could be collected by whichever thread allocates next, e.g. a device thread of a later test,
    and a destructor run there aborted the process once in about three full runs (test_head_tracking). That is a
    defect of its own (issue 17: objects freed off the main thread), not fixed by this fixture."""
    yield
    gc.collect()

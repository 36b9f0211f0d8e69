"""The pytest plug-in ``openflipper`` (entry point pytest11): options and fixtures.

Options (also settable as ini keys ``of_reference_dir``, ``of_results_dir``,
``of_data_dir``, relative to the rootdir):
  --of-accept               a compared image that matches no reference joins the pool
  --of-replace-references   every compared image becomes the only reference of its case
  --of-reference-dir DIR    the reference pool (default: references)
  --of-results-dir DIR      where actual/expected/diff images of failures go (default: test-results)
  --of-data-dir DIR         the folder the ``of_data_dir`` fixture returns
"""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from .assertions import settings
from .reference_pool import ReferencePool

_DIRS = {"reference_dir": ("references", "the reference image pool"),
         "results_dir": ("test-results", "where images of failed comparisons are written"),
         "data_dir": ("", "the test data folder returned by the of_data_dir fixture")}


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("openflipper", "openflipper image regression")
    group.addoption("--of-accept", action="store_true",
                    help="accept images that match no reference into the pool (adds one more reference)")
    group.addoption("--of-replace-references", action="store_true",
                    help="make every compared image the only reference of its case")
    for key, (default, text) in _DIRS.items():
        option = "--of-" + key.replace("_", "-")
        group.addoption(option, default=None, metavar="DIR", help=f"{text} (ini: of_{key})")
        parser.addini(f"of_{key}", f"{text}, relative to the rootdir", default=default)


def _directory(config: pytest.Config, key: str) -> Path | None:
    value = config.getoption("of_" + key) or os.environ.get(f"OPENFLIPPER_{key.upper()}") or config.getini(f"of_{key}")
    if not value:
        return None
    path = Path(value)
    return path if path.is_absolute() else Path(config.rootpath) / path


def pytest_configure(config: pytest.Config) -> None:
    if config.getoption("of_accept") and config.getoption("of_replace_references"):
        raise pytest.UsageError("--of-accept and --of-replace-references exclude each other")
    settings.reference_dir = _directory(config, "reference_dir")
    settings.results_dir = _directory(config, "results_dir")
    settings.accept = "replace" if config.getoption("of_replace_references") else (
        "add" if config.getoption("of_accept") else "")
    settings.accepted = []


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item: pytest.Item):
    settings.current_test = item.nodeid.split("::", 1)[-1]
    try:
        yield
    finally:
        settings.current_test = ""


def pytest_terminal_summary(terminalreporter, exitstatus, config) -> None:
    if settings.accepted:
        terminalreporter.section("openflipper: accepted reference images")
        for path in settings.accepted:
            terminalreporter.write_line(str(path))


@pytest.fixture
def of_scene():
    """A fresh, empty openflipper Scene."""
    import openflipper as of

    return of.Scene()


@pytest.fixture
def of_view(of_scene):
    """A 256x256 headless view of ``of_scene`` (shaded renderer, smooth draw mode)."""
    return of_scene.view(width=256, height=256)


@pytest.fixture(scope="session")
def of_data_dir(pytestconfig) -> Path:
    """The test data folder (--of-data-dir, OPENFLIPPER_DATA_DIR or the ini key of_data_dir)."""
    path = _directory(pytestconfig, "data_dir")
    if path is None:
        pytest.fail("no data folder configured: pass --of-data-dir, set OPENFLIPPER_DATA_DIR or the ini key of_data_dir",
                    pytrace=False)
    if not path.is_dir():
        pytest.fail(f"the data folder {path} does not exist", pytrace=False)
    return path


@pytest.fixture(scope="session")
def of_reference_pool() -> ReferencePool:
    """The configured reference pool."""
    return ReferencePool(settings.reference_dir)

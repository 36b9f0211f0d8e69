"""The pytest plug-in ``openflipper`` (entry point pytest11): options and fixtures.

Options (also settable as ini keys ``of_reference_dir``, ``of_results_dir``,
``of_data_dir``). A folder given on the command line is relative to the
working directory; one from the ini file (or a default) to the ini file's
folder, or the working directory when there is no ini file. Never pytest's
rootdir: pytest chooses it before it knows plug-in options, so
``--of-data-dir DIR`` (with a space) counts DIR among the test paths and,
without an ini file, can make the rootdir ``/``.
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
        parser.addini(f"of_{key}", f"{text}, relative to the ini file's folder", default=default)


def _directory(config: pytest.Config, key: str) -> Path | None:
    given = config.getoption("of_" + key) or os.environ.get(f"OPENFLIPPER_{key.upper()}")
    value = given or config.getini(f"of_{key}")
    if not value:
        return None
    path = Path(value)
    if path.is_absolute():
        return path
    cwd = Path(config.invocation_params.dir)
    return (cwd if given or config.inipath is None else Path(config.inipath).parent) / path


def _warn_about_rootdir(config: pytest.Config) -> None:
    """Says why pytest's rootdir lies above every test path when one of our folders caused it."""
    args = config.invocation_params.args
    spaced = [args[i + 1] for i, a in enumerate(args[:-1]) if a in {"--of-" + k.replace("_", "-") for k in _DIRS}]
    if not spaced or config.inipath is not None:
        return
    cwd = Path(config.invocation_params.dir)
    tests = [(cwd / a.split("::")[0]).resolve() for a in config.args] or [cwd]
    expected = Path(os.path.commonpath([cwd.resolve(), *tests]))
    root = Path(config.rootpath).resolve()
    if root != expected and expected.is_relative_to(root):
        config.issue_config_time_warning(pytest.PytestConfigWarning(
            f"pytest chose the rootdir {root} because it read {', '.join(spaced)} as test paths (it picks the rootdir "
            f"before plug-in options are known); openflipper's folders do not depend on it, but pytest's cache does: "
            f"write --of-...-dir=DIR, or add an ini file (pytest.ini) to the project"), stacklevel=2)


def pytest_configure(config: pytest.Config) -> None:
    if config.getoption("of_accept") and config.getoption("of_replace_references"):
        raise pytest.UsageError("--of-accept and --of-replace-references exclude each other")
    _warn_about_rootdir(config)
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

"""The desktop app's log widget (under Xvfb, as tests_py/test_app.py): plug-in load errors and
warnings logged at start-up, before the window existed, are in it, ahead of what the window
logs itself; Python `logging` records reach it with their levels and logger names, once each,
and its level and text filters hide what they should. The expected messages come from the
plug-in manager's own records (of.plugins.list())."""
from __future__ import annotations

import pytest

from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

BROKEN_IMPORT = "raise ImportError('this plug-in file is broken on purpose')\n"
FAILING_INIT = """
import openflipper as of


class FailingInit(of.Plugin):
    name = "failing_init"

    def init(self):
        raise RuntimeError("init fails on purpose")
"""
MISMATCH = """
import openflipper as of


class Mismatch(of.Plugin):
    name = "mismatch"
    interfaces = ("Renderer",)  # and registers no renderer: loaded, with a warning
"""

DRIVE = r"""
import logging
out["records_at_start"] = app.window.log_records()
out["plugin_records"] = [r for r in of.plugins.list() if r["name"] in ("broken_import", "failing_init", "mismatch")]
logging.warning("a warning from a script")
tool = logging.getLogger("mytool")
tool.setLevel(logging.DEBUG)
tool.debug("debug detail %d", 42)
tool.error("an error from mytool")
of.logging_bridge.log(30, "cppside", "a C++ logger warning")
app.process_events(0.1)
out["records"] = app.window.log_records()
out["shown_warnings"] = app.window.log_shown(30)
out["shown_mytool_debug"] = app.window.log_shown(10, "mytool")
out["shown_info"] = app.window.log_shown(20)
"""


@pytest.fixture(scope="module")
def log_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_log")
    plugins = tmp / "plugins"
    plugins.mkdir()
    (plugins / "broken_import.py").write_text(BROKEN_IMPORT)
    (plugins / "failing_init.py").write_text(FAILING_INIT)
    (plugins / "mismatch.py").write_text(MISMATCH)
    mp = pytest.MonkeyPatch()
    mp.setenv("OPENFLIPPER_PLUGIN_PATH", str(plugins))
    try:
        return run_app_script(display, tmp, [], "import openflipper.logging_bridge\n" + DRIVE)
    finally:
        mp.undo()


def test_start_up_plugin_errors_and_warnings_are_in_the_log_before_the_window_records(log_run):
    r = log_run
    by_name = {p["name"]: p for p in r["plugin_records"]}
    assert by_name["broken_import"]["status"] == "failed" and by_name["failing_init"]["status"] == "failed"
    assert by_name["mismatch"]["status"] == "loaded" and by_name["mismatch"]["problems"]
    records = [tuple(x) for x in r["records_at_start"]]
    messages = [m for _, _, m in records]

    def index(level, *parts):
        hits = [i for i, (lv, _, m) in enumerate(records) if lv == level and all(p in m for p in parts)]
        assert hits, (level, parts, records)
        return hits[0]

    broken = index(40, "broken_import", by_name["broken_import"]["reason"])
    failing = index(40, "failing_init", by_name["failing_init"]["reason"])
    mismatch = index(30, "mismatch", by_name["mismatch"]["problems"][0])
    window = index(20, "viewport context")  # logged once the window's GL context is up
    assert max(broken, failing, mismatch) < window, messages


def test_python_logging_records_keep_their_levels_and_names_once_each(log_run):
    records = [tuple(x) for x in log_run["records"]]
    assert records.count((30, "root", "a warning from a script")) == 1
    assert records.count((10, "mytool", "debug detail 42")) == 1
    assert records.count((40, "mytool", "an error from mytool")) == 1
    assert records.count((30, "cppside", "a C++ logger warning")) == 1  # through the C++ logger, not again through the bridge


def test_level_and_text_filters(log_run):
    r = log_run
    assert "[warning] root: a warning from a script" in r["shown_warnings"]
    assert "[error] mytool: an error from mytool" in r["shown_warnings"]
    assert not any("debug detail" in line for line in r["shown_warnings"])
    assert r["shown_mytool_debug"] == ["[debug] mytool: debug detail 42", "[error] mytool: an error from mytool"]
    assert not any("debug detail" in line for line in r["shown_info"])
    assert any("a C++ logger warning" in line for line in r["shown_info"])

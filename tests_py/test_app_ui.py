"""UI that scripts and Python plug-ins build in the desktop app at run time (under Xvfb, as
tests_py/test_app.py): a Qt Designer .ui file loaded as a dock, a declarative of.ui toolbox,
menu actions, their removal, and a plug-in's UI made again when it is reloaded.

Clicks and key presses are QTest events on the real widgets. What the callables do to the
scene is compared with the same plug-in call made headless here on a fresh copy of the mesh."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import openflipper as of
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

UI_FILE = Path(__file__).parent / "fixtures" / "ui" / "smooth_panel.ui"

PLUGIN = '''
import openflipper as of


class UiPlug(of.Plugin):
    name = "uiplug"
    description = "a plug-in with a panel and a menu action"

    def init_ui(self, window):
        window.add_toolbox(TITLE, [of.ui.Label(TITLE, name="greeting"), of.ui.Button("Go", on_click=self.go)])
        window.add_action("Plug-in menu/Go", self.go)

    def go(self):
        pass
'''

DRIVE = r"""
import logging
# the UI this test makes (the shipped plug-ins' own, e.g. cut_plane_tool's Tools menu action, apart)
tested_ui = lambda: [e for e in app.window.script_ui() if e["owner"] != "cut_plane_tool"]
mesh = app.scene.load(SAMPLE)
other = app.scene.load(SAMPLE)

# -- a Designer file as a dock: its slider moved by keys, its button clicked
panel = app.window.load_ui(UI_FILE, dock="right")
out["panel"] = {"title": panel.title, "kind": panel.kind, "owner": panel.owner, "names": panel.names}
out["docks_with_panel"] = app.window.docks
out["slider_start"] = panel.value("iterations")
clicks = []

def apply():
    n = panel.value("iterations")
    clicks.append(n)
    app.scene.plugins.smoother.smooth(mesh, iterations=n)

panel.button("apply").clicked(apply)
app.test.ui_key(panel, "iterations", "Right", times=2)
app.test.ui_click(panel, "apply")
out["clicks"] = clicks
np.save(OUT_DIR + "/ui_points.npy", np.asarray(mesh.points))
out["commands_after_ui"] = app.window.script_commands()
try:
    panel.value("no_such_widget")
except KeyError as exc:
    out["missing_widget_error"] = str(exc)

# -- the declarative toolbox: float slider, number, choice, button
changes = []

def run():
    app.scene.plugins.smoother.smooth(other, iterations=tool.value("iterations"), component=tool.value("component"),
                                      max_distance=tool.value("strength"))

tool = app.window.add_toolbox("My tool", [
    of.ui.Slider("strength", 0.0, 0.01, value=0.002, on_change=changes.append),
    of.ui.Number("iterations", 1, 50, value=3),
    of.ui.Choice("component", ["tangential", "normal", "tangential_normal"], value="tangential_normal"),
    of.ui.Button("Run", on_click=run),
])
out["tool"] = {"title": tool.title, "kind": tool.kind, "strength": tool.value("strength")}
app.test.ui_key(tool, "strength", "PgUp", times=2)  # two pages of 10 of the slider's 1000 steps
app.test.ui_key(tool, "iterations", "Up", times=4)
tool.set_value("component", "normal")
app.test.ui_click(tool, "Run")
out["tool_values"] = {"strength": tool.value("strength"), "iterations": tool.value("iterations"), "component": tool.value("component")}
out["strength_changes"] = changes
np.save(OUT_DIR + "/tool_points.npy", np.asarray(other.points))
out["commands_after_tool"] = app.window.script_commands()
out["docks_with_tool"] = app.window.docks

# -- a menu action, and an exception in a callable is logged, not raised
fired = []
action = app.window.add_action("Scripted/Sub menu/Fire", lambda: fired.append(1), shortcut="Ctrl+Shift+F")
app.test.menu("Scripted/Sub menu/Fire")
out["fired"] = len(fired)

def broken():
    raise RuntimeError("callable failed on purpose")

tool.button("Run").clicked(broken)
app.test.ui_click(tool, "Run")
out["errors"] = [r[2] for r in app.window.log_records(40)]
out["script_ui"] = tested_ui()

# -- a toolbar action, and a Designer file as a dialog
tool_fired = []
tool_action = app.window.add_action("Fire from the toolbar", lambda: tool_fired.append(1), toolbar=True)
app.test.toolbar_click("Scripts", "Fire from the toolbar")
out["tool_fired"] = len(tool_fired)
dialog = app.window.load_ui(UI_FILE, dock="dialog", title="Smooth dialog")
out["dialog"] = {"kind": dialog.kind, "value": dialog.value("iterations"), "shown": app.window.dialogs}
dialog.remove()
tool_action.remove()
app.process_events(0.1)
out["dialogs_after_remove"] = app.window.dialogs
try:
    app.test.toolbar_click("Scripts", "Fire from the toolbar")
except ValueError as exc:
    out["toolbar_after_remove"] = str(exc)

# -- removal
panel.remove()
tool.remove()
action.remove()
app.process_events(0.1)
out["docks_after_remove"] = app.window.docks
out["script_ui_after_remove"] = tested_ui()
out["removed"] = [panel.removed, tool.removed, action.removed]
try:
    app.test.menu("Scripted/Sub menu/Fire")
except ValueError as exc:
    out["menu_after_remove"] = str(exc)
try:
    panel.value("iterations")
except ValueError as exc:
    out["value_after_remove"] = str(exc)

# -- a plug-in's UI: made on load, removed and made again on reload
with open(PLUGIN_FILE, "w") as f:
    f.write("TITLE = 'Plug-in panel v1'\n" + PLUGIN)
of.plugins.load(PLUGIN_FILE)
out["plugin_ui"] = tested_ui()
app.test.menu("Plug-in menu/Go")
with open(PLUGIN_FILE, "w") as f:
    f.write("TITLE = 'Plug-in panel v2'\n" + PLUGIN)
of.plugins.reload("uiplug")
app.process_events(0.1)
out["plugin_ui_reloaded"] = tested_ui()
out["docks_reloaded"] = app.window.docks
app.test.menu("Plug-in menu/Go")
out["ui_log"] = [r[2] for r in app.window.log_records(20) if r[1] == "ui"]
"""


@pytest.fixture(scope="module")
def ui_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_ui")
    body = "\n".join([f"SAMPLE = {str(of.sample_path())!r}", f"UI_FILE = {str(UI_FILE)!r}", f"OUT_DIR = {str(tmp)!r}",
                      f"PLUGIN_FILE = {str(tmp / 'uiplug.py')!r}", f"PLUGIN = {PLUGIN!r}", DRIVE])
    return tmp, run_app_script(display, tmp, [], body)


def smoothed(**kwargs) -> np.ndarray:
    scene = of.Scene()
    mesh = scene.load(of.sample_path())
    scene.plugins.smoother.smooth(mesh, **kwargs)
    return np.asarray(mesh.points)


def test_ui_file_loads_as_a_dock_and_its_button_runs_the_callable(ui_run):
    tmp, r = ui_run
    assert r["panel"]["title"] == "Smooth panel" and r["panel"]["kind"] == "dock" and r["panel"]["owner"] == ""
    assert {"iterations", "apply", "caption"} <= set(r["panel"]["names"])
    assert "Smooth panel" in r["docks_with_panel"]
    assert r["slider_start"] == 5
    assert r["clicks"] == [7]  # two steps right from the .ui file's 5
    np.testing.assert_array_equal(np.load(tmp / "ui_points.npy"), smoothed(iterations=7))
    assert any("smooth(" in c and "iterations=7" in c for c in r["commands_after_ui"]), r["commands_after_ui"]
    assert "no_such_widget" in r["missing_widget_error"] and "apply" in r["missing_widget_error"]


def test_declarative_toolbox_reads_its_widgets_and_runs_the_button(ui_run):
    tmp, r = ui_run
    assert r["tool"] == {"title": "My tool", "kind": "toolbox", "strength": pytest.approx(0.002)}
    values = r["tool_values"]
    assert values["strength"] == pytest.approx(0.002 + 2 * 10 * 0.01 / 1000)
    assert values["iterations"] == 7 and values["component"] == "normal"
    assert len(r["strength_changes"]) == 2 and r["strength_changes"][-1] == pytest.approx(values["strength"])
    assert "My tool" in r["docks_with_tool"]
    expected = smoothed(iterations=7, component="normal", max_distance=values["strength"])
    np.testing.assert_array_equal(np.load(tmp / "tool_points.npy"), expected)
    assert any("component='normal'" in c or 'component="normal"' in c for c in r["commands_after_tool"]), r["commands_after_tool"]


def test_menu_action_runs_and_a_raising_callable_is_logged(ui_run):
    _, r = ui_run
    assert r["fired"] == 1
    assert any("callable failed on purpose" in e and "My tool" in e for e in r["errors"]), r["errors"]
    kinds = sorted((e["kind"], e["title"]) for e in r["script_ui"])
    assert kinds == [("action", "Scripted/Sub menu/Fire"), ("dock", "Smooth panel"), ("toolbox", "My tool")]


def test_toolbar_action_and_dialog(ui_run):
    _, r = ui_run
    assert r["tool_fired"] == 1
    assert r["dialog"] == {"kind": "dialog", "value": 5, "shown": ["Smooth dialog"]}
    assert r["dialogs_after_remove"] == []
    assert "no toolbar 'Scripts' is shown" in r["toolbar_after_remove"]


def test_removal_removes_the_widgets_and_the_menus_made_for_them(ui_run):
    _, r = ui_run
    assert r["removed"] == [True, True, True]
    assert r["script_ui_after_remove"] == []
    assert "Smooth panel" not in r["docks_after_remove"] and "My tool" not in r["docks_after_remove"]
    assert "Toolboxes" in r["docks_after_remove"]
    assert "no menu entry 'Scripted'" in r["menu_after_remove"]
    assert "removed" in r["value_after_remove"]


def test_plugin_ui_is_made_on_load_and_again_on_reload(ui_run):
    _, r = ui_run
    assert sorted((e["kind"], e["title"], e["owner"]) for e in r["plugin_ui"]) == [
        ("action", "Plug-in menu/Go", "uiplug"), ("toolbox", "Plug-in panel v1", "uiplug")]
    assert sorted((e["kind"], e["title"], e["owner"]) for e in r["plugin_ui_reloaded"]) == [
        ("action", "Plug-in menu/Go", "uiplug"), ("toolbox", "Plug-in panel v2", "uiplug")]
    assert "Plug-in panel v2" in r["docks_reloaded"] and "Plug-in panel v1" not in r["docks_reloaded"]
    assert any("removed toolbox 'Plug-in panel v1' of plug-in uiplug" in m for m in r["ui_log"]), r["ui_log"]

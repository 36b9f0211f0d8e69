"""Edit > Undo and Redo in the desktop app (under Xvfb, as tests_py/test_app.py): over two
objects changed in turn, Undo reverts the latest change of either, newest first, and Redo
re-applies them; both are recorded; an undo or redo typed in the console is followed (Redo
re-applies a console undo). Points are compared with the file as loaded and with the
same smoothing done headless here."""
from __future__ import annotations

import os

import numpy as np
import pytest

import openflipper as of
from test_app import display, run_app_script  # noqa: F401 - the Xvfb fixture and the runner of the app tests

DRIVE = r"""
a = app.scene.load(SAMPLE)
b = app.scene.load(SAMPLE)
app.process_events(0.1)
out["labels"] = [app.window.edit_actions()]
app.scene.plugins.smoother.smooth(a, iterations=2)
app.scene.plugins.smoother.smooth(b, iterations=5)
app.process_events(0.1)
out["labels"].append(app.window.edit_actions())
snap = lambda tag: (np.save(f"{OUT_DIR}/{tag}_a.npy", np.asarray(a.points)), np.save(f"{OUT_DIR}/{tag}_b.npy", np.asarray(b.points)))
app.test.menu("Edit/Undo")
snap("undo1")
out["labels"].append(app.window.edit_actions())
app.test.menu("Edit/Undo")
snap("undo2")
out["labels"].append(app.window.edit_actions())
app.test.menu("Edit/Redo")
snap("redo1")
out["labels"].append(app.window.edit_actions())
out["log"] = app.scene.script_log()[-3:]
# the same by the keys of the Edit menu's actions
app.test.shortcut(out["labels"][0]["undo"]["shortcut"])
snap("key_undo")
app.test.shortcut(out["labels"][0]["redo"]["shortcut"])
snap("key_redo")
"""


@pytest.fixture(scope="module")
def edit_run(display, tmp_path_factory):  # noqa: F811
    tmp = tmp_path_factory.mktemp("app_edit")
    body = f"SAMPLE = {str(of.sample_path())!r}\nOUT_DIR = {str(tmp)!r}\n" + DRIVE
    return tmp, run_app_script(display, tmp, [], body)


def headless(iterations: int) -> np.ndarray:
    scene = of.Scene()
    mesh = scene.load(of.sample_path())
    if iterations:
        scene.plugins.smoother.smooth(mesh, iterations=iterations)
    return np.asarray(mesh.points)


def test_undo_reverts_the_latest_change_of_any_object_and_redo_reapplies_it(edit_run):
    tmp, r = edit_run
    original, two, five = headless(0), headless(2), headless(5)
    load = lambda tag, o: np.load(tmp / f"{tag}_{o}.npy")
    np.testing.assert_array_equal(load("undo1", "a"), two)  # the latest change was b's
    np.testing.assert_array_equal(load("undo1", "b"), original)
    np.testing.assert_array_equal(load("undo2", "a"), original)
    np.testing.assert_array_equal(load("undo2", "b"), original)
    np.testing.assert_array_equal(load("redo1", "a"), two)  # redo: the last undone first
    np.testing.assert_array_equal(load("redo1", "b"), original)
    assert [line.split("(")[0] for line in r["log"]] == ["scene.undo", "scene.undo", "scene.redo"]


def test_the_undo_and_redo_shortcuts_do_what_the_menu_does(edit_run):
    tmp, _ = edit_run
    original, two = headless(0), headless(2)
    load = lambda tag, o: np.load(tmp / f"{tag}_{o}.npy")
    np.testing.assert_array_equal(load("key_undo", "a"), original)  # the shortcut undid a's redone change
    np.testing.assert_array_equal(load("key_redo", "a"), two)
    np.testing.assert_array_equal(load("key_redo", "b"), original)


def test_edit_menu_labels_and_shortcuts_follow_the_history(edit_run):
    _, r = edit_run
    start, after_changes, after_undo, after_two, after_redo = r["labels"]
    assert start["undo"] == {"text": "&Undo", "enabled": False, "shortcut": start["undo"]["shortcut"]}
    assert start["undo"]["shortcut"] and start["redo"]["shortcut"]  # the platform's standard keys (Ctrl+Z, ...)
    assert after_changes["undo"]["enabled"] and "smoother.smooth" in after_changes["undo"]["text"]
    assert not after_changes["redo"]["enabled"]
    assert after_undo["undo"]["enabled"] and after_undo["redo"]["enabled"]
    assert not after_two["undo"]["enabled"]
    assert after_redo["undo"]["enabled"] and after_redo["redo"]["enabled"]


def test_preferences_and_recent_files_persist_between_sessions(display, tmp_path):  # noqa: F811
    first = run_app_script(display, tmp_path, [], f"""
app.window.load([{str(of.sample_path())!r}])
app.window.layout = "quad"
app.window.log_shown(30)
out["layout"] = app.window.layout
""")
    assert first["layout"] == "quad"
    second = run_app_script(display, tmp_path, [], """
out["layout"] = app.window.layout
out["log_level"] = app.window.log_level
out["recent"] = app.window.recent_files
""")
    assert second["layout"] == "quad" and second["log_level"] == 30
    assert second["recent"] == [os.path.abspath(str(of.sample_path()))]
    third = run_app_script(display, tmp_path, [], 'out["layout"] = app.window.layout', "--layout", "vertical")
    assert third["layout"] == "vertical"  # asked for on the command line: the preference gives way


CONSOLE_UNDO = r"""
a = app.scene.load(SAMPLE)
b = app.scene.load(SAMPLE)
app.process_events(0.1)
app.scene.plugins.smoother.smooth(a, iterations=2)
app.scene.plugins.smoother.smooth(b, iterations=5)
app.process_events(0.1)
snap = lambda tag: (np.save(f"{OUT_DIR}/{tag}_a.npy", np.asarray(a.points)), np.save(f"{OUT_DIR}/{tag}_b.npy", np.asarray(b.points)))
app.test.console_type("scene.undo(scene.objects[0])")  # a's change, the older one, undone by hand
app.process_events(0.1)
snap("console_undo")
out["labels"] = [app.window.edit_actions()]
app.test.menu("Edit/Redo")
snap("menu_redo")
out["labels"].append(app.window.edit_actions())
app.test.menu("Edit/Undo")  # the newest change again: a's redone one
snap("menu_undo")
app.test.console_type("scene.redo(scene.objects[0])")  # a redo typed in the console leaves nothing for the menu
app.process_events(0.1)
out["labels"].append(app.window.edit_actions())
out["log"] = app.scene.script_log()[-4:]
"""


def test_an_undo_typed_in_the_console_is_redone_by_the_edit_menu(display, tmp_path):  # noqa: F811
    body = f"SAMPLE = {str(of.sample_path())!r}\nOUT_DIR = {str(tmp_path)!r}\n" + CONSOLE_UNDO
    r = run_app_script(display, tmp_path, [], body)
    original, two, five = headless(0), headless(2), headless(5)
    load = lambda tag, o: np.load(tmp_path / f"{tag}_{o}.npy")
    np.testing.assert_array_equal(load("console_undo", "a"), original)
    np.testing.assert_array_equal(load("console_undo", "b"), five)
    after_console_undo, after_menu_redo, after_console_redo = r["labels"]
    assert after_console_undo["redo"]["enabled"]  # the menu offers the console's undo back
    np.testing.assert_array_equal(load("menu_redo", "a"), two)  # Redo re-applied the console's undo
    np.testing.assert_array_equal(load("menu_redo", "b"), five)
    assert not after_menu_redo["redo"]["enabled"]
    np.testing.assert_array_equal(load("menu_undo", "a"), original)  # the redone step is the newest
    np.testing.assert_array_equal(load("menu_undo", "b"), five)
    assert not after_console_redo["redo"]["enabled"] and after_console_redo["undo"]["enabled"]
    assert [line.split("(")[0] for line in r["log"]] == ["scene.undo", "scene.redo", "scene.undo", "scene.redo"]

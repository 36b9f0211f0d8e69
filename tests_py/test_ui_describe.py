"""openflipper.ui describes widgets for the app's script panels without Qt: it imports with no Qt
loaded, and a description that could not become a working widget is refused with a message
naming the widget and what is wrong."""
from __future__ import annotations

import subprocess
import sys

import pytest

import openflipper as of
from gl_qt_loaded import DEFINE_GL_OR_QT_LOADED


def test_of_ui_loads_no_qt():
    code = DEFINE_GL_OR_QT_LOADED + (
            "import openflipper as of\n"
            "w = [of.ui.Slider('s', 0.0, 1.0), of.ui.Button('Run', on_click=print), of.ui.Choice('c', ['a', 'b'])]\n"
            "assert not gl_or_qt_loaded(), gl_or_qt_loaded()\n"
            "print([x.kind for x in w])\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "['slider', 'button', 'choice']"


def test_defaults_follow_the_description():
    s = of.ui.Slider("strength", 0.0, 1.0)
    assert s.value == 0.0 and s.is_float
    assert not of.ui.Slider("n", 1, 10).is_float
    assert of.ui.Number("x", value=0.5).is_float and not of.ui.Number("k", 0, 9, value=3).is_float
    assert of.ui.Choice("mode", ["a", "b"]).value == "a"
    assert of.ui.Button("Run").name == "Run"


@pytest.mark.parametrize("make, message", [
    (lambda: of.ui.Slider("s", 1.0, 0.0), "of.ui.Slider 's': min (1.0) must be below max (0.0)"),
    (lambda: of.ui.Slider("s", 0, 10, value=11), "of.ui.Slider 's': value 11 is outside [0, 10]"),
    (lambda: of.ui.Slider("", 0, 1), "of.ui.Slider: name must be a non-empty string"),
    (lambda: of.ui.Number("n", 0, 5, value=9), "of.ui.Number 'n': value 9 is outside [0, 5]"),
    (lambda: of.ui.Choice("c", []), "of.ui.Choice 'c': options must not be empty"),
    (lambda: of.ui.Choice("c", ["a"], value="b"), "of.ui.Choice 'c': value 'b' is not one of ['a']"),
])
def test_bad_descriptions_raise_value_error_naming_the_widget(make, message):
    with pytest.raises(ValueError) as info:
        make()
    assert message in str(info.value)


def test_a_callback_that_is_not_callable_raises_type_error():
    with pytest.raises(TypeError, match="of.ui.Button 'Run': on_click must be callable"):
        of.ui.Button("Run", on_click="run")

"""Widgets described in Python, for the desktop app's script-built panels::

    panel = of.app.window.add_toolbox("Smooth", [
        of.ui.Slider("strength", 0.0, 1.0, value=0.5),
        of.ui.Number("iterations", 1, 100, value=10),
        of.ui.Button("Run", on_click=run),
    ])
    panel.value("strength")

This module only describes widgets (plain dataclasses): it imports no Qt,
so plug-ins can build their descriptions anywhere and the app turns them
into Qt widgets (``of.app.window.add_toolbox``). Each input widget has a
``name`` (the panel's ``value(name)`` / ``widget(name)`` look it up) and an
optional ``on_change(value)``; a Button has ``on_click()``. Labels default
to the name.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

__all__ = ["Button", "Checkbox", "Choice", "Label", "Number", "Slider", "Text", "Widget"]


def _check_name(kind: str, name: str) -> None:
    if not isinstance(name, str) or not name:
        raise ValueError(f"of.ui.{kind}: name must be a non-empty string, got {name!r}")


def _check_callable(kind: str, name: str, what: str, fn: Callable | None) -> None:
    if fn is not None and not callable(fn):
        raise TypeError(f"of.ui.{kind} '{name}': {what} must be callable, got {fn!r}")


@dataclass
class Widget:
    """Base of the widget descriptions: ``kind`` names the Qt widget the app makes."""

    kind = ""


@dataclass
class Slider(Widget):
    """A slider from min to max; a float one when either bound or the value is a float (``steps`` positions)."""

    name: str
    min: float
    max: float
    value: float | None = None
    label: str | None = None
    on_change: Callable[[Any], Any] | None = None
    steps: int = 1000
    kind = "slider"

    def __post_init__(self) -> None:
        _check_name("Slider", self.name)
        _check_callable("Slider", self.name, "on_change", self.on_change)
        if not self.min < self.max:
            raise ValueError(f"of.ui.Slider '{self.name}': min ({self.min}) must be below max ({self.max})")
        if self.value is None:
            self.value = self.min
        if not self.min <= self.value <= self.max:
            raise ValueError(f"of.ui.Slider '{self.name}': value {self.value} is outside [{self.min}, {self.max}]")
        if self.steps < 1:
            raise ValueError(f"of.ui.Slider '{self.name}': steps must be at least 1, got {self.steps}")

    @property
    def is_float(self) -> bool:
        return any(isinstance(v, float) for v in (self.min, self.max, self.value))


@dataclass
class Number(Widget):
    """A spin box; integers unless ``decimals`` is given or a bound / the value is a float."""

    name: str
    min: float = -1e9
    max: float = 1e9
    value: float = 0
    decimals: int | None = None
    label: str | None = None
    on_change: Callable[[Any], Any] | None = None
    kind = "number"

    def __post_init__(self) -> None:
        _check_name("Number", self.name)
        _check_callable("Number", self.name, "on_change", self.on_change)
        if not self.min <= self.value <= self.max:
            raise ValueError(f"of.ui.Number '{self.name}': value {self.value} is outside [{self.min}, {self.max}]")

    @property
    def is_float(self) -> bool:
        return self.decimals is not None or isinstance(self.value, float)


@dataclass
class Checkbox(Widget):
    name: str
    value: bool = False
    label: str | None = None
    on_change: Callable[[bool], Any] | None = None
    kind = "checkbox"

    def __post_init__(self) -> None:
        _check_name("Checkbox", self.name)
        _check_callable("Checkbox", self.name, "on_change", self.on_change)


@dataclass
class Choice(Widget):
    """A combo box of ``options`` (strings); its value is the chosen text."""

    name: str
    options: Sequence[str] = field(default_factory=tuple)
    value: str | None = None
    label: str | None = None
    on_change: Callable[[str], Any] | None = None
    kind = "choice"

    def __post_init__(self) -> None:
        _check_name("Choice", self.name)
        _check_callable("Choice", self.name, "on_change", self.on_change)
        self.options = [str(o) for o in self.options]
        if not self.options:
            raise ValueError(f"of.ui.Choice '{self.name}': options must not be empty")
        if self.value is None:
            self.value = self.options[0]
        if self.value not in self.options:
            raise ValueError(f"of.ui.Choice '{self.name}': value {self.value!r} is not one of {self.options}")


@dataclass
class Text(Widget):
    """A one-line text field."""

    name: str
    value: str = ""
    label: str | None = None
    on_change: Callable[[str], Any] | None = None
    kind = "text"

    def __post_init__(self) -> None:
        _check_name("Text", self.name)
        _check_callable("Text", self.name, "on_change", self.on_change)


@dataclass
class Label(Widget):
    """A line of text; ``name`` lets scripts change it (``panel.set_value(name, text)``)."""

    text: str
    name: str = ""
    kind = "label"


@dataclass
class Button(Widget):
    """A push button; ``name`` defaults to its text (``panel.button("Run")``)."""

    text: str
    on_click: Callable[[], Any] | None = None
    name: str = ""
    kind = "button"

    def __post_init__(self) -> None:
        if not self.name:
            self.name = self.text
        _check_name("Button", self.name)
        _check_callable("Button", self.name, "on_click", self.on_click)

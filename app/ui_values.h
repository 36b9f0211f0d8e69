#pragma once
// The value of a script UI's input widget as Python sees it, and its
// signals connected to Python callables. One table for the widget kinds
// Designer files and openflipper.ui forms use: sliders (int, or float when
// made by a float openflipper.ui.Slider), spin boxes, check boxes and other
// checkable buttons, line edits, text edits, combo boxes, labels.
#include <QString>
#include <pybind11/pybind11.h>

class QWidget;

namespace ofapp {

namespace py = pybind11;

// A slider that stands for a float range carries these properties (the slider itself is int).
inline constexpr const char* kFloatMin = "of_float_min";
inline constexpr const char* kFloatMax = "of_float_max";

py::object widget_value(QWidget* w);                    // throws py::type_error for a widget without a value
void set_widget_value(QWidget* w, const py::object& v);  // throws py::type_error / py::value_error
// fn() on click (buttons, actions in menus go elsewhere); throws py::type_error for a widget that is not a button.
void connect_clicked(QWidget* w, py::object fn, const QString& what);
// fn(value) whenever the value changes (by the user or by set_widget_value).
void connect_changed(QWidget* w, py::object fn, const QString& what);

}  // namespace ofapp

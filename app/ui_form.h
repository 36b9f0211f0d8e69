#pragma once
// Panels for ScriptUi: a Qt Designer .ui file loaded at run time
// (QUiLoader), or a form built from openflipper.ui widget descriptions
// (Slider, Number, Checkbox, Choice, Text, Label, Button), their
// on_change / on_click callables connected. Widgets carry their names as
// object names, so a panel looks up both kinds alike.
#include <QString>
#include <pybind11/pybind11.h>

class QWidget;

namespace ofapp {

namespace py = pybind11;

// Throws py::value_error naming the file when it cannot be read or is not a .ui file.
QWidget* load_ui_file(const QString& path);
// widgets: a sequence of openflipper.ui.Widget; title names the panel in callback errors. Throws py::type_error / py::value_error.
QWidget* build_form(const py::sequence& widgets, const QString& title);

}  // namespace ofapp

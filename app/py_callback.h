#pragma once
// PyCallback: a Python callable owned by a Qt object (its parent: the widget
// or action whose signal calls it), so it goes when that object goes. The
// callable is released with the GIL held; a call runs through with_python,
// so an exception is logged, never thrown into Qt's event loop.
#include <QObject>
#include <QString>
#include <functional>
#include <pybind11/pybind11.h>

namespace ofapp {

namespace py = pybind11;

class PyCallback : public QObject {
public:
    PyCallback(py::object fn, QString what, QObject* parent) : QObject(parent), fn_(std::move(fn)), what_(std::move(what)) {}
    ~PyCallback() override {
        py::gil_scoped_acquire gil;
        fn_ = py::object();
    }
    // Calls fn() or fn(value); false if it raised (logged).
    bool call() const;
    bool call(const std::function<py::object()>& value) const;

private:
    py::object fn_;
    QString what_;  // for the log: "panel 'Smooth', apply clicked"
};

}  // namespace ofapp

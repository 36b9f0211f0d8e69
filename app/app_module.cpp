// openflipper._app: the desktop app as a Python extension (Qt 6). The
// launcher openflipper-app and `openflipper app` call openflipper.app.main(),
// which creates an App and runs it; inside, of.app is that App.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "application.h"
#include "app_bindings.h"
#include "log_feed.h"

namespace py = pybind11;

PYBIND11_MODULE(_app, m) {
    m.doc() = "The openflipper desktop app (Qt 6); use openflipper.app";
    py::module_::import("openflipper._core");  // Scene, Camera, ... are its types
    ofapp::bind_window_view(m);
    ofapp::bind_window(m);
    ofapp::bind_test_hooks(m);
    ofapp::bind_timeline(m);
    m.def("capture_log", [] { ofapp::LogFeed::instance().start(); },
          "Keeps every log record from now on for the window's log widget (openflipper.app.main calls it before plug-ins load).");
    m.def("log_record", [](int level, const std::string& source, const std::string& message) {
        ofapp::LogFeed::instance().push(level, QString::fromStdString(source), QString::fromStdString(message));
    }, py::arg("level"), py::arg("source"), py::arg("message"), "A Python logging record for the log widget (any thread).");
    py::class_<ofapp::Application>(m, "App", "The running desktop app: of.app inside it.")
        .def(py::init<py::object, py::object, py::object, int, int, const std::string&>(), py::arg("scene"), py::arg("console"),
             py::arg("attach_view"), py::arg("width") = 1200, py::arg("height") = 800, py::arg("layout") = "")
        .def("run", &ofapp::Application::run, py::arg("files"), py::arg("script") = "", py::arg("script_argv") = std::vector<std::string>{},
             py::arg("quit_after_script") = false, "Shows the window and runs until it closes; returns the exit code.")
        .def_property_readonly("scene", &ofapp::Application::scene, "The Scene the window shows.")
        .def_property_readonly("view", &ofapp::Application::view,
                               "The window's View: its layout and viewports are the window's (the same model as scene.view()).")
        // Handles keep the App alive: no dangling pointer if a script keeps one.
        .def_property_readonly("window", py::cpp_function([](ofapp::Application& a) { return ofapp::WindowHandle{&a}; }, py::keep_alive<0, 1>()),
                               "The main window.")
        .def_property_readonly("test", py::cpp_function([](ofapp::Application& a) { return ofapp::TestHooks{&a}; }, py::keep_alive<0, 1>()),
                               "Input as a user gives it (QTest events), for tests.")
        .def("quit", &ofapp::Application::quit, py::arg("code") = 0, "Closes the window; the app exits with code.")
        .def("process_events", &ofapp::Application::process_events, py::arg("seconds") = 0.0,
             "Runs the event loop (repaints, queued events) once, or for `seconds`.")
        .def("wait_jobs", &ofapp::Application::wait_jobs, py::arg("timeout") = 60.0,
             "Runs the event loop until no toolbox job runs; False on timeout.")
        .def("__repr__", [](ofapp::Application&) { return std::string("<openflipper app>"); });
}

#pragma once
// Application: one run of the desktop app. It owns the QApplication and the
// main window, shows the Python Scene it was given (of.default_scene()),
// loads the files, runs the start-up script once the window is up, and
// keeps the GIL only while Python runs (jobs and Python plug-ins take it
// on their threads). openflipper.app.main() creates it; Python sees it as
// of.app.
#include <QString>
#include <memory>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

#include "openflipper/core/scene.h"

class QApplication;

namespace ofapp {

namespace py = pybind11;

class MainWindow;

class Application {
public:
    // scene: an openflipper.Scene; console: openflipper.app.Console; attach_view: openflipper.View.attached,
    // called once with (scene, WindowView) to make of.app.view. layout "": the preference saved by the last session.
    Application(py::object scene, py::object console, py::object attach_view, int width, int height, const std::string& layout);
    ~Application();

    // Shows the window, loads files, runs the script (if any) and the event loop; returns the exit code.
    // quit_after_script: exit when the script ends (1 if it raised).
    int run(const std::vector<std::string>& files, const std::string& script, const std::vector<std::string>& script_argv,
            bool quit_after_script);

    const py::object& scene() const { return py_scene_; }
    of::Scene& cpp_scene() { return *scene_; }
    MainWindow& window();         // throws std::runtime_error off the GUI thread or once the window is closed
    bool has_window() const { return window_ != nullptr; }
    py::object view();            // the window's openflipper.View (the same object every time)
    void quit(int code);
    // Runs the event loop for a while (at least once) without the GIL.
    void process_events(double seconds);
    bool wait_jobs(double timeout_s);  // true once no GUI job runs

private:
    void run_script(const std::string& path, const std::vector<std::string>& argv, bool quit_after);
    bool wait_for_gl(double timeout_s);

    std::unique_ptr<QApplication> qapp_;
    std::shared_ptr<of::Scene> scene_;
    py::object py_scene_, console_, attach_view_;
    int width_, height_;
    std::string layout_;
    std::unique_ptr<MainWindow> window_;
    py::object view_;  // of.app.view, made on first use
    int exit_code_ = 0;
};

}  // namespace ofapp

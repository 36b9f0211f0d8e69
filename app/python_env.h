#pragma once
// Calling Python from Qt callbacks. The GUI thread holds the GIL only
// while it runs Python (jobs and Python plug-ins take it on their worker
// threads); a Python exception in a callback is logged, never propagated
// into Qt's event loop.
#include <pybind11/pybind11.h>

#include <functional>
#include <string>

namespace ofapp {

namespace py = pybind11;

// Runs fn with the GIL held. A Python or C++ exception is logged as an
// error ("app", prefixed with what), with its traceback unless brief (for
// expected failures such as a file that does not load); returns false then.
bool with_python(const std::string& what, const std::function<void()>& fn, bool brief = false);

// Called on the GUI thread whenever Python has run there (with_python, the
// event pump's subscribers, of.app.process_events): Python may have moved a
// camera, which publishes no event (viewport_widget.h). One listener, the window's.
void set_python_ran_listener(std::function<void()> fn);
void python_ran();

// "Traceback ...\nValueError: ..." of a caught Python exception.
std::string format_exception(py::error_already_set& e);

}  // namespace ofapp

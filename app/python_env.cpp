#include "python_env.h"

#include "openflipper/core/logger.h"

namespace ofapp {

std::string format_exception(py::error_already_set& e) {
    try {
        py::object tb = py::module_::import("traceback");
        py::object lines = tb.attr("format_exception")(e.type(), e.value(), e.trace());
        return py::str("").attr("join")(lines).cast<std::string>();
    } catch (...) {
        return e.what();
    }
}

namespace {
std::function<void()>& python_ran_listener() {
    static std::function<void()> fn;
    return fn;
}
}  // namespace

void set_python_ran_listener(std::function<void()> fn) { python_ran_listener() = std::move(fn); }

void python_ran() {
    if (python_ran_listener()) python_ran_listener()();
}

bool with_python(const std::string& what, const std::function<void()>& fn, bool brief) {
    struct Ran {
        ~Ran() { python_ran(); }
    } ran;  // also after an exception: it may have changed the view before raising
    py::gil_scoped_acquire gil;
    try {
        fn();
        return true;
    } catch (py::error_already_set& e) {
        std::string text = brief ? py::str(e.type().attr("__name__")).cast<std::string>() + ": " + py::str(e.value()).cast<std::string>()
                                 : format_exception(e);
        while (!text.empty() && text.back() == '\n') text.pop_back();
        of::log().error("app", what + ": " + text);
    } catch (const std::exception& e) {
        of::log().error("app", what + ": " + e.what());
    }
    return false;
}

}  // namespace ofapp

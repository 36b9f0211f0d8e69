#include "openflipper/bindings/call_values.h"

namespace of::py_bind {

namespace {

// to_value(h), its TypeError or ValueError prefixed with `where`.
Value converted(const std::string& where, const py::handle& h) {
    try {
        return to_value(h);
    } catch (const py::type_error& e) {
        throw py::type_error(where + ": " + e.what());
    } catch (const py::value_error& e) {
        throw py::value_error(where + ": " + e.what());
    }
}

}  // namespace

std::vector<Value> positional_values(const std::string& function, const py::args& args) {
    std::vector<Value> out;
    size_t i = 0;
    for (auto a : args) out.push_back(converted(function + ": positional argument " + std::to_string(++i), a));
    return out;
}

Args keyword_values(const std::string& function, const py::kwargs& kwargs) {
    Args out;
    for (auto [k, v] : kwargs) {
        const std::string name = py::str(k);
        out[name] = converted(function + ": parameter '" + name + "'", v);
    }
    return out;
}

Value result_value(const std::string& function, const py::handle& result) {
    try {
        return to_value(result);
    } catch (const py::type_error&) {
        throw py::type_error(function + " returned a value of type '" + std::string(py::str(py::type::handle_of(result).attr("__name__"))) +
                             "', which a plug-in function cannot return (it may return None, bool, int, float, str, a scene "
                             "object, a numpy array, a list of numbers or a dict of such scalars)");
    } catch (const py::value_error& e) {
        throw py::value_error(function + " returned a value that cannot be passed on: " + e.what());
    }
}

}  // namespace of::py_bind

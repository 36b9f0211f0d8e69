#pragma once
// The values of one registry call from Python: its arguments, and a Python
// plug-in function's result. A value that cannot cross (an int beyond 64
// bits, an object of another type) raises naming the function and the
// parameter, or saying that it is the function's result.
#include <string>
#include <vector>

#include "openflipper/bindings/bindings.h"
#include "openflipper/core/function_registry.h"

namespace of::py_bind {

std::vector<Value> positional_values(const std::string& function, const py::args& args);
Args keyword_values(const std::string& function, const py::kwargs& kwargs);
Value result_value(const std::string& function, const py::handle& result);

}  // namespace of::py_bind

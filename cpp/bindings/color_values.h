#pragma once
// Colors assigned from Python (mesh vertex and face colors, point-cloud
// colors) are stored as float RGBA in 0..1. One rule for every setter.
#include <string>

#include "openflipper/bindings/bindings.h"

namespace of::py_bind {

// values as float32, same shape: float arrays as they are (0..1), uint8
// arrays (0..255) divided by 255. Other dtypes (other integers, bools,
// strings) raise TypeError naming the dtype and the two accepted ones.
py::array color_values(const py::handle& values, const std::string& what);

}  // namespace of::py_bind

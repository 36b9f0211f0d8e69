#pragma once
// Selection masks assigned from Python (mesh.selection.vertices = mask and
// the same for every type): one rule for all.
#include <string>

#include "openflipper/bindings/bindings.h"

namespace of::py_bind {

// values as an (n,) bool mask: bools, or numbers that are all 0 or 1.
// Anything else is refused, never read as truth values: strings and objects
// ("False" would be true) with TypeError naming the dtype, NaN and other
// numbers with ValueError naming the element, another shape with ValueError.
// `what` names the mask in messages ("selection.vertices").
NdArray mask_values(const py::handle& values, size_t n, const std::string& what);

}  // namespace of::py_bind

#pragma once
// Sines and cosines of many angles at once, the inner cost of posing a
// skeleton: SLEEF's vectorized sincos (1-ulp accurate, two lanes, the best
// instruction set chosen at run time) on x86-64, std::sin/std::cos
// elsewhere.
#include <cstddef>

namespace of {

// sines[i], cosines[i] of degrees[i] * pi / 180 for i < n.
void sincos_degrees(const double* degrees, size_t n, double* sines, double* cosines);

}  // namespace of

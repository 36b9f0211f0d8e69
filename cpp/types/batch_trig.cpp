#include "openflipper/types/batch_trig.h"

#include <cmath>
#include <numbers>

#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#include <sleef.h>
#define OF_SLEEF_SSE2 1
#endif

namespace of {

void sincos_degrees(const double* degrees, size_t n, double* sines, double* cosines) {
    constexpr double kRadians = std::numbers::pi / 180.0;
    size_t i = 0;
#ifdef OF_SLEEF_SSE2
    const __m128d k = _mm_set1_pd(kRadians);
    for (; i + 2 <= n; i += 2) {
        const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_mul_pd(_mm_loadu_pd(degrees + i), k));
        _mm_storeu_pd(sines + i, r.x);
        _mm_storeu_pd(cosines + i, r.y);
    }
#endif
    for (; i < n; ++i) {
        sines[i] = std::sin(degrees[i] * kRadians);
        cosines[i] = std::cos(degrees[i] * kRadians);
    }
}

}  // namespace of

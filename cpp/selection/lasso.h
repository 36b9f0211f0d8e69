#pragma once
// Lasso kernels (meshoptimizer style): spans in, caller-owned output,
// no allocation in the inner loops, no throws after validation. The polygon
// is in window coordinates (see view_math.h) and is tested with the
// even-odd rule, so self-intersecting polygons are allowed: a point is
// inside where a ray from it crosses the outline an odd number of times.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "openflipper/selection/view_math.h"

namespace of::sel {

// Throws InvalidInput unless the polygon has >= 3 finite points and a
// non-zero area (a degenerate polygon selects nothing and is an error).
void check_polygon(const double* xy, size_t count);

// Even-odd point-in-polygon test. A grid of up to 513 x 513 cells over the
// polygon's box answers most queries by one lookup: a cell at least one cell
// away from every edge is wholly in or out (its center decides, by the same
// rule). The other cells use the exact test, with the edges bucketed into
// horizontal bands so a query looks only at the edges crossing its band.
class PolygonTester {
public:
    PolygonTester(const double* xy, size_t count);  // precondition: check_polygon
    bool inside(double x, double y) const {
        if (!(x >= x0_ && x <= x1_ && y >= y0_ && y <= y1_)) return false;
        const size_t i = std::min(size_t((x - x0_) * inv_cell_), nx_ - 1);
        const size_t j = std::min(size_t((y - y0_) * inv_cell_), ny_ - 1);
        const uint8_t c = cells_[j * nx_ + i];
        return c == kMixed ? inside_exact(x, y) : c != 0;
    }
    // The band test alone (no grid), for any point.
    bool inside_exact(double x, double y) const {
        if (!(x >= x0_ && x <= x1_ && y >= y0_ && y <= y1_)) return false;
        const int b = std::clamp(int((y - y0_) * inv_band_), 0, bands_ - 1);
        bool in = false;
        const double* e = edges_.data() + 4 * size_t(band_offsets_[size_t(b)]);
        const double* end = edges_.data() + 4 * size_t(band_offsets_[size_t(b) + 1]);
        for (; e != end; e += 4) in ^= ((e[0] > y) != (e[1] > y)) & (x < (y - e[0]) * e[3] + e[2]);
        return in;
    }

private:
    static constexpr uint8_t kMixed = 2;
    void build_grid(const double* xy, size_t count);
    double x0_, x1_, y0_, y1_, inv_band_, inv_cell_ = 0;
    int bands_;
    size_t nx_ = 1, ny_ = 1;
    std::vector<uint32_t> band_offsets_;  // bands_ + 1
    std::vector<double> edges_;           // 4 per entry: ay, by, ax, (bx - ax) / (by - ay)
    std::vector<uint8_t> cells_;          // nx_ * ny_: 0 out, 1 in, kMixed: ask inside_exact
};

// Volume lasso: out[i] = 1 if point i (points[i*stride .. +3], doubles) lies
// in front of the eye (clip w > 0) and its projection by mvp
// (projection * view * model) into a width x height window is inside the
// polygon, else 0. out must hold count bytes. Returns the number of 1s.
// Runs in parallel for large counts.
size_t volume_lasso(uint8_t* out, const double* points, size_t count, size_t stride, const Mat4& mvp,
                    int width, int height, const double* polygon, size_t polygon_count);
// The same with a tester built once (the polygon's grid).
size_t volume_lasso(uint8_t* out, const double* points, size_t count, size_t stride, const Mat4& mvp,
                    int width, int height, const PolygonTester& tester);

// Projects count points to window coordinates: out_xy (2*count doubles),
// out_w (count doubles: clip w, <= 0 behind the eye). Returns count.
size_t project_points(double* out_xy, double* out_w, const double* points, size_t count, size_t stride,
                      const Mat4& mvp, int width, int height);

// Runs body(begin, end) over [0, n) in parallel chunks (TBB, the project's
// one parallel runtime); serial below `grain` items.
void parallel_ranges(size_t n, size_t grain, void (*body)(size_t, size_t, void*), void* ctx);

template <class F>
void parallel_for_ranges(size_t n, size_t grain, F&& f) {
    parallel_ranges(n, grain, [](size_t b, size_t e, void* c) { (*static_cast<F*>(c))(b, e); }, &f);
}

}  // namespace of::sel

#include "openflipper/selection/lasso.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "openflipper/core/errors.h"

namespace of::sel {

void check_polygon(const double* xy, size_t count) {
    if (count < 3)
        throw InvalidInput("a lasso polygon needs at least 3 points, got " + std::to_string(count));
    double area2 = 0, minx = xy[0], maxx = xy[0], miny = xy[1], maxy = xy[1];
    for (size_t i = 0; i < count; ++i) {
        double ax = xy[2 * i], ay = xy[2 * i + 1];
        if (!std::isfinite(ax) || !std::isfinite(ay))
            throw InvalidInput("lasso polygon point " + std::to_string(i) + " is not finite");
        size_t j = (i + 1) % count;
        area2 += ax * xy[2 * j + 1] - xy[2 * j] * ay;
        minx = std::min(minx, ax), maxx = std::max(maxx, ax);
        miny = std::min(miny, ay), maxy = std::max(maxy, ay);
    }
    double scale = std::max(maxx - minx, maxy - miny);
    // Self-intersecting outlines can have a zero signed area and still enclose
    // regions; reject only outlines whose points are (nearly) collinear.
    bool collinear = true;
    for (size_t i = 1; i + 1 < count && collinear; ++i)
        for (size_t j = i + 1; j < count; ++j) {
            double c = (xy[2 * i] - xy[0]) * (xy[2 * j + 1] - xy[1]) - (xy[2 * i + 1] - xy[1]) * (xy[2 * j] - xy[0]);
            if (std::fabs(c) > 1e-12 * scale * scale) {
                collinear = false;
                break;
            }
        }
    if (!(scale > 0) || collinear || (std::fabs(area2) == 0 && count == 3))
        throw InvalidInput("lasso polygon is degenerate (zero area: all points coincide or are collinear)");
}

PolygonTester::PolygonTester(const double* xy, size_t count) {
    x0_ = x1_ = xy[0];
    y0_ = y1_ = xy[1];
    for (size_t i = 1; i < count; ++i) {
        x0_ = std::min(x0_, xy[2 * i]), x1_ = std::max(x1_, xy[2 * i]);
        y0_ = std::min(y0_, xy[2 * i + 1]), y1_ = std::max(y1_, xy[2 * i + 1]);
    }
    bands_ = int(std::clamp<size_t>(count * 2, 1, 4096));
    double h = y1_ - y0_;
    inv_band_ = h > 0 ? bands_ / h : 0;
    auto band_of = [&](double y) { return std::clamp(int((y - y0_) * inv_band_), 0, bands_ - 1); };
    std::vector<uint32_t> counts(size_t(bands_) + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        for (size_t i = 0; i < count; ++i) {
            size_t j = (i + 1) % count;
            double ay = xy[2 * i + 1], by = xy[2 * j + 1];
            if (ay == by) continue;  // horizontal edges never cross a horizontal ray
            int b0 = band_of(std::min(ay, by)), b1 = band_of(std::max(ay, by));
            for (int b = b0; b <= b1; ++b) {
                if (pass == 0) {
                    ++counts[size_t(b) + 1];
                } else {
                    double* e = &edges_[4 * size_t(counts[size_t(b)]++)];
                    e[0] = ay, e[1] = by, e[2] = xy[2 * i], e[3] = (xy[2 * j] - xy[2 * i]) / (by - ay);
                }
            }
        }
        if (pass == 0) {
            for (int b = 0; b < bands_; ++b) counts[size_t(b) + 1] += counts[size_t(b)];
            band_offsets_ = counts;
            edges_.resize(4 * size_t(counts[size_t(bands_)]));
        }
    }
    build_grid(xy, count);
}

void PolygonTester::build_grid(const double* xy, size_t count) {
    const double cell = std::max(std::max(x1_ - x0_, y1_ - y0_) / 512.0, 1.0);  // at least a pixel
    inv_cell_ = 1.0 / cell;
    nx_ = std::min(size_t((x1_ - x0_) * inv_cell_), size_t(512)) + 1;
    ny_ = std::min(size_t((y1_ - y0_) * inv_cell_), size_t(512)) + 1;
    cells_.assign(nx_ * ny_, 0);
    // Each cell center's parity by the exact rule: crossings right of it, sorted per row.
    std::vector<double> xs;
    for (size_t j = 0; j < ny_; ++j) {
        const double yc = y0_ + (double(j) + 0.5) * cell;
        const int b = std::clamp(int((yc - y0_) * inv_band_), 0, bands_ - 1);
        xs.clear();
        for (uint32_t k = band_offsets_[size_t(b)]; k < band_offsets_[size_t(b) + 1]; ++k) {
            const double* e = &edges_[4 * size_t(k)];
            if ((e[0] > yc) != (e[1] > yc)) xs.push_back((yc - e[0]) * e[3] + e[2]);
        }
        std::sort(xs.begin(), xs.end());
        size_t k = 0;
        for (size_t i = 0; i < nx_; ++i) {
            const double xc = x0_ + (double(i) + 0.5) * cell;
            while (k < xs.size() && !(xc < xs[k])) ++k;  // xs[k..] lie right of the center
            cells_[j * nx_ + i] = uint8_t((xs.size() - k) & 1);
        }
    }
    // Cells within one cell of an edge (rounding of the cell index included) are mixed.
    auto index = [&](double v, double lo, size_t n) {
        return size_t(std::clamp(std::floor((v - lo) * inv_cell_), 0.0, double(n - 1)));
    };
    for (size_t a = 0; a < count; ++a) {
        const size_t c = (a + 1) % count;
        const double ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * c], by = xy[2 * c + 1];
        const double ylo = std::min(ay, by), yhi = std::max(ay, by);
        const size_t r0 = index(ylo - cell, y0_, ny_), r1 = index(yhi + cell, y0_, ny_);
        for (size_t r = r0; r <= r1; ++r) {
            const double lo = std::max(y0_ + (double(r) - 1.0) * cell, ylo);
            const double hi = std::min(y0_ + (double(r) + 2.0) * cell, yhi);
            if (lo > hi) continue;
            double xa = std::min(ax, bx), xb = std::max(ax, bx);
            if (ay != by) {
                const double s = (bx - ax) / (by - ay), u = ax + (lo - ay) * s, v = ax + (hi - ay) * s;
                xa = std::min(u, v), xb = std::max(u, v);
            }
            const size_t i0 = index(xa - cell, x0_, nx_), i1 = index(xb + cell, x0_, nx_);
            std::fill(cells_.begin() + ptrdiff_t(r * nx_ + i0), cells_.begin() + ptrdiff_t(r * nx_ + i1 + 1), kMixed);
        }
    }
}

void parallel_ranges(size_t n, size_t grain, void (*body)(size_t, size_t, void*), void* ctx) {
    if (n <= grain) {
        if (n) body(0, n, ctx);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain),
                      [&](const tbb::blocked_range<size_t>& r) { body(r.begin(), r.end(), ctx); });
}

namespace {
inline bool project(const Mat4& m, const double* p, double w_half, double h_half, double& x, double& y, double& w) {
    const Clip c = clip_of(m, p);
    w = c.w;
    if (!(w > 0)) return false;
    x = (c.x / w + 1.0) * w_half;
    y = (1.0 - c.y / w) * h_half;
    return true;
}
}  // namespace

size_t project_points(double* out_xy, double* out_w, const double* points, size_t count, size_t stride,
                      const Mat4& mvp, int width, int height) {
    double wh = 0.5 * width, hh = 0.5 * height;
    parallel_for_ranges(count, 16384, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            double x = 0, y = 0, w = 0;
            project(mvp, points + i * stride, wh, hh, x, y, w);
            out_xy[2 * i] = x, out_xy[2 * i + 1] = y, out_w[i] = w;
        }
    });
    return count;
}

size_t volume_lasso(uint8_t* out, const double* points, size_t count, size_t stride, const Mat4& mvp,
                    int width, int height, const double* polygon, size_t polygon_count) {
    return volume_lasso(out, points, count, stride, mvp, width, height, PolygonTester(polygon, polygon_count));
}

size_t volume_lasso(uint8_t* out, const double* points, size_t count, size_t stride, const Mat4& mvp,
                    int width, int height, const PolygonTester& tester) {
    const double wh = 0.5 * width, hh = 0.5 * height;
    std::atomic<size_t> total{0};
    parallel_for_ranges(count, 16384, [&](size_t b, size_t e) {
        const Mat4 m = mvp;  // locals: byte stores to `out` would alias everything the loop reads
        const double* const pts = points;
        const size_t st = stride;
        size_t n = 0;
        constexpr size_t kBlock = 256;
        uint8_t block[kBlock];  // results land here (cannot alias), then one copy to out
        for (size_t i0 = b; i0 < e; i0 += kBlock) {
            const size_t len = std::min(kBlock, e - i0);
            for (size_t k = 0; k < len; ++k) {
                const double* p = pts + (i0 + k) * st;
                const Clip c = clip_of(m, p);
                const uint8_t in = c.w > 0 && tester.inside((c.x / c.w + 1.0) * wh, (1.0 - c.y / c.w) * hh);
                block[k] = in;
                n += in;
            }
            std::copy(block, block + len, out + i0);
        }
        total += n;
    });
    return total;
}

}  // namespace of::sel

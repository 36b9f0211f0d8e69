#include "openflipper/types/volume/volume_view.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::volume {

using detail::parallel_for_each;

std::vector<CutSide> classify_cells(const VolumeMeshObject& vm) {
    const size_t nc = vm.n_cells();
    std::vector<CutSide> sides(nc, CutSide::Kept);
    const CutPlane* plane = vm.cut_plane();
    if (!plane) return sides;
    const double* P = vm.points().data();
    const auto& n = plane->normal;
    const double d = n[0] * plane->point[0] + n[1] * plane->point[1] + n[2] * plane->point[2];
    // +1 in front of the plane, -1 behind it, 0 on it.
    const auto side = [&](int32_t v) {
        const double* p = P + 3 * size_t(v);
        const double x = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - d;
        return x > 0 ? 1 : x < 0 ? -1 : 0;
    };
    const auto classify = [](size_t front, size_t behind) {
        return front == 0 ? CutSide::Kept : behind == 0 ? CutSide::Removed : CutSide::Cut;
    };
    if (const CellVertices* cv = vm.cell_vertices()) {
        parallel_for_each(nc, [&](size_t c) {
            size_t front = 0, behind = 0;
            for (int32_t i : cv->cell(c)) {
                const int s = side(i);
                front += s > 0, behind += s < 0;
            }
            sides[c] = classify(front, behind);
        });
        return sides;
    }
    const auto faces = vm.faces();
    parallel_for_each(nc, [&](size_t c) {
        size_t front = 0, behind = 0;
        for (int32_t h : faces->cell(c))
            for (int32_t v : faces->face(size_t(h >> 1))) {
                const int s = side(v);
                front += s > 0, behind += s < 0;
            }
        sides[c] = classify(front, behind);
    });
    return sides;
}

std::vector<float> color_map(const std::vector<double>& values, double lo, double hi) {
    static const std::array<std::array<float, 3>, 9> stops = {{{0.267f, 0.005f, 0.329f},
                                                              {0.279f, 0.175f, 0.483f},
                                                              {0.230f, 0.322f, 0.546f},
                                                              {0.173f, 0.449f, 0.558f},
                                                              {0.128f, 0.567f, 0.551f},
                                                              {0.157f, 0.684f, 0.502f},
                                                              {0.369f, 0.789f, 0.383f},
                                                              {0.678f, 0.864f, 0.190f},
                                                              {0.993f, 0.906f, 0.144f}}};
    std::vector<float> out(4 * values.size());
    parallel_for_each(values.size(), [&](size_t i) {
        float* c = &out[4 * i];
        const double x = values[i];
        c[3] = 1;
        if (std::isnan(x)) {
            c[0] = c[1] = c[2] = 0.5f;
            return;
        }
        const double t = hi > lo ? std::clamp((x - lo) / (hi - lo), 0.0, 1.0) : 0.5;
        const double s = t * double(stops.size() - 1);
        const size_t k = std::min(size_t(s), stops.size() - 2);
        const float w = float(s - double(k));
        for (size_t a = 0; a < 3; ++a) c[a] = stops[k][a] * (1 - w) + stops[k + 1][a] * w;
    });
    return out;
}

void color_cells(VolumeMeshObject& vm, const std::vector<double>& values, const std::string& what, double lo, double hi) {
    if (values.size() != vm.n_cells())
        throw InvalidInput("color_cells: " + std::to_string(values.size()) + " values for " + std::to_string(vm.n_cells()) + " cells");
    if (lo > hi) {
        bool seen = false;
        for (double x : values) {
            if (std::isnan(x)) continue;
            lo = seen ? std::min(lo, x) : x;
            hi = seen ? std::max(hi, x) : x;
            seen = true;
        }
    }
    vm.cell_colors() = color_map(values, lo, hi);
    vm.colored_by() = what;
}

}  // namespace of::volume

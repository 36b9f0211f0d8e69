#include "openflipper/selection/visibility_rays.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "openflipper/selection/lasso.h"
#include "openflipper/selection/mesh_bvh.h"

namespace of::sel {

size_t cast_rays(uint8_t* in, uint8_t want, const double* points, size_t count, size_t stride, const Mat4& mvp,
                 int width, int height, const TriangleBvh& bvh, double eps) {
    Mat4 inv;
    invert(mvp, inv);
    // The points to cast, gathered in parallel in index order...
    constexpr size_t kChunk = 65536;
    const size_t n_chunks = (count + kChunk - 1) / kChunk;
    std::vector<size_t> offset(n_chunks + 1, 0);
    parallel_for_ranges(n_chunks, 1, [&](size_t b, size_t e) {
        for (size_t c = b; c < e; ++c) {
            size_t n = 0;
            for (size_t i = c * kChunk; i < std::min(count, (c + 1) * kChunk); ++i) n += in[i] == want;
            offset[c + 1] = n;
        }
    });
    for (size_t c = 0; c < n_chunks; ++c) offset[c + 1] += offset[c];
    std::vector<uint32_t> listed(offset.back()), tile_of(offset.back());
    // ...then by 8x8-pixel tile (counting sort), so each packet's rays are neighbours.
    constexpr int kTile = 8;
    const int tx = (width + kTile - 1) / kTile, ty = (height + kTile - 1) / kTile;
    parallel_for_ranges(n_chunks, 1, [&](size_t b, size_t e) {
        for (size_t c = b; c < e; ++c) {
            size_t k = offset[c];
            for (size_t i = c * kChunk; i < std::min(count, (c + 1) * kChunk); ++i) {
                if (in[i] != want) continue;
                const Clip p = clip_of(mvp, points + i * stride);  // in front of the eye: the lasso said so
                const double x = (p.x / p.w + 1.0) * 0.5 * width, y = (1.0 - p.y / p.w) * 0.5 * height;
                const int cx = int(std::clamp(x / kTile, 0.0, tx - 1.0)), cy = int(std::clamp(y / kTile, 0.0, ty - 1.0));
                listed[k] = uint32_t(i), tile_of[k++] = uint32_t(cy * tx + cx);
            }
        }
    });
    std::vector<uint32_t> start(size_t(tx) * size_t(ty) + 1, 0);
    for (uint32_t t : tile_of) ++start[t + 1];
    for (size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
    std::vector<uint32_t> order(listed.size());
    for (size_t k = 0; k < listed.size(); ++k) order[start[tile_of[k]]++] = listed[k];
    // Packets of 16 from the start of the order, whatever the threads: the same packets every run.
    constexpr size_t kPacket = 16;
    std::atomic<size_t> rays{0};
    parallel_for_ranges((order.size() + kPacket - 1) / kPacket, 64, [&](size_t b, size_t e) {
        Ray ray[kPacket];
        double tnear[kPacket], tfar[kPacket];
        uint32_t idx[kPacket];
        uint8_t hit[kPacket];
        size_t cast = 0;
        for (size_t pk = b; pk < e; ++pk) {
            int n = 0;
            for (size_t k = pk * kPacket; k < std::min(order.size(), (pk + 1) * kPacket); ++k) {
                const uint32_t i = order[k];
                const double* p = points + size_t(i) * stride;
                const Clip c = clip_of(mvp, p);
                const double nz = c.z / c.w;
                in[i] = nz >= -1.0 && nz <= 1.0;
                if (!in[i]) continue;
                const Vec3 near = transform_point(inv, {c.x / c.w, c.y / c.w, -1.0});
                const Vec3 d{p[0] - near[0], p[1] - near[1], p[2] - near[2]};
                const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                if (!(len > eps)) continue;  // at the near plane: nothing can be in front
                ray[n] = Ray{near, d};
                tnear[n] = 0.0;
                tfar[n] = 1.0 - eps / len;
                idx[n++] = i;
            }
            if (n == 0) continue;
            bvh.occluded16(ray, tnear, tfar, n, hit);
            cast += size_t(n);
            for (int j = 0; j < n; ++j)
                if (hit[j]) in[idx[j]] = 0;
        }
        rays += cast;
    });
    return rays;
}

}  // namespace of::sel

#include "openflipper/selection/visibility.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include "openflipper/selection/lasso.h"
#include "openflipper/selection/mesh_bvh.h"

namespace of::sel {

namespace {

constexpr uint8_t kNeedsRay = 2;
constexpr uint64_t kEmpty = ~uint64_t(0);

struct Clip {
    double x, y, z, w;
};
inline Clip clip_of(const Mat4& m, const double* p) {
    return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
            m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14], m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15]};
}

// Exact visibility rays for the points with in[i] == want: in[i] becomes 1
// (visible) or 0. Returns the number of rays cast.
size_t cast_rays(uint8_t* in, uint8_t want, const double* points, size_t count, size_t stride, const Mat4& mvp,
                 int width, int height, const TriangleBvh& bvh, double eps) {
    Mat4 inv;
    invert(mvp, inv);
    // Candidates by 8x8-pixel tile (counting sort), so each packet's rays are neighbours.
    constexpr int kTile = 8;
    const int tx = (width + kTile - 1) / kTile, ty = (height + kTile - 1) / kTile;
    std::vector<uint32_t> start(size_t(tx) * size_t(ty) + 1, 0);
    thread_local std::vector<uint32_t> tile_of;  // reused: no 4 bytes per point zeroed each call
    if (tile_of.size() < count) tile_of.resize(count);
    for (size_t i = 0; i < count; ++i) {
        if (in[i] != want) continue;
        const Clip c = clip_of(mvp, points + i * stride);  // in front of the eye: the lasso said so
        const double x = (c.x / c.w + 1.0) * 0.5 * width, y = (1.0 - c.y / c.w) * 0.5 * height;
        const int cx = int(std::clamp(x / kTile, 0.0, tx - 1.0)), cy = int(std::clamp(y / kTile, 0.0, ty - 1.0));
        tile_of[i] = uint32_t(cy * tx + cx);
        ++start[tile_of[i] + 1];
    }
    for (size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
    std::vector<uint32_t> order(start.back());
    for (size_t i = 0; i < count; ++i)
        if (in[i] == want) order[start[tile_of[i]]++] = uint32_t(i);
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

// Window position and rd = 1 - z_ndc (2 at the near plane, 0 at the far
// plane): rd is affine in window space, like z_ndc, and as a float it is
// finest far from the near plane, where a perspective's z_ndc is coarsest.
struct Projected {
    float x, y, rd;
    int16_t cx, cy;  // floor(x - 0.5), floor(y - 0.5) clamped to [-1, 32766]: the pixel center left/above
};
// The front triangle's rd at a pixel center and its window-space gradient; rd < 0: no triangle.
struct Plane {
    float rd, gx, gy;
};

// Per-thread scratch, grown on demand and kept.
class Scratch {
public:
    Projected* projected(size_t n) { return grow(projected_, n); }
    uint64_t* keys(size_t n) { return grow(keys_, n); }
    Plane* planes(size_t n) { return grow(planes_, n); }

private:
    template <class T>
    static T* grow(std::vector<T>& v, size_t n) {
        if (v.size() < n) v.resize(n);
        return v.data();
    }
    std::vector<Projected> projected_;
    std::vector<uint64_t> keys_;
    std::vector<Plane> planes_;
};

// Pixels [x0, x1] x [y0, y1] (inclusive) of the view.
struct Region {
    int x0, y0, x1, y1;
    size_t width() const { return size_t(x1 - x0 + 1); }
    size_t size() const { return width() * size_t(y1 - y0 + 1); }
};

// Depth buffer of the triangles over `r`: each pixel center keeps the front
// triangle (largest rd in [0, 2]), as a 64-bit key (inverted rd bits, then the
// triangle: ties go to the lower index) set by atomic min, so threads may
// share pixels and the result does not depend on their order.
void rasterize(uint64_t* keys, const Region& r, const Projected* pv, const uint32_t* tris, size_t n_tris) {
    const size_t row = r.width();
    parallel_for_ranges(n_tris, 16384, [&](size_t b, size_t e) {
        for (size_t t = b; t < e; ++t) {
            Projected A = pv[tris[3 * t]], B = pv[tris[3 * t + 1]], C = pv[tris[3 * t + 2]];
            // Pixel centers inside the triangle's box, by integers: most sub-pixel triangles have none.
            const int ix0 = std::max(std::min({A.cx, B.cx, C.cx}) + 1, r.x0), ix1 = std::min(int(std::max({A.cx, B.cx, C.cx})), r.x1);
            if (ix0 > ix1) continue;
            const int iy0 = std::max(std::min({A.cy, B.cy, C.cy}) + 1, r.y0), iy1 = std::min(int(std::max({A.cy, B.cy, C.cy})), r.y1);
            if (iy0 > iy1) continue;
            float area = (B.x - A.x) * (C.y - A.y) - (B.y - A.y) * (C.x - A.x);
            if (!(area != 0.0f)) continue;  // edge-on
            if (area < 0) std::swap(B, C), area = -area;
            const float inv_area = 1.0f / area;
            for (int iy = iy0; iy <= iy1; ++iy) {
                const float py = float(iy) + 0.5f;
                for (int ix = ix0; ix <= ix1; ++ix) {
                    const float px = float(ix) + 0.5f;
                    const float w0 = (C.x - B.x) * (py - B.y) - (C.y - B.y) * (px - B.x);
                    const float w1 = (A.x - C.x) * (py - C.y) - (A.y - C.y) * (px - C.x);
                    const float w2 = (B.x - A.x) * (py - A.y) - (B.y - A.y) * (px - A.x);
                    if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                    const float rd = (w0 * A.rd + w1 * B.rd + w2 * C.rd) * inv_area;
                    if (!(rd > 0.0f && rd <= 2.0f)) continue;  // beyond the far or before the near plane
                    const uint64_t key = (uint64_t(~std::bit_cast<uint32_t>(rd)) << 32) | uint64_t(t);
                    std::atomic_ref<uint64_t> slot(keys[size_t(iy - r.y0) * row + size_t(ix - r.x0)]);
                    uint64_t cur = slot.load(std::memory_order_relaxed);
                    while (key < cur && !slot.compare_exchange_weak(cur, key, std::memory_order_relaxed)) {
                    }
                }
            }
        }
    });
}

// Keys -> planes: the winner's rd at the center and its gradient.
void planes_of(Plane* planes, const uint64_t* keys, const Region& r, const Projected* pv, const uint32_t* tris) {
    parallel_for_ranges(r.size(), 8192, [&](size_t b, size_t e) {
        for (size_t k = b; k < e; ++k) {
            if (keys[k] == kEmpty) {
                planes[k] = {-1.0f, 0.0f, 0.0f};
                continue;
            }
            const size_t t = size_t(keys[k] & 0xffffffffu);
            const Projected &A = pv[tris[3 * t]], &B = pv[tris[3 * t + 1]], &C = pv[tris[3 * t + 2]];
            const float ux = B.x - A.x, uy = B.y - A.y, uz = B.rd - A.rd;
            const float vx = C.x - A.x, vy = C.y - A.y, vz = C.rd - A.rd;
            const float nz = ux * vy - uy * vx;  // != 0: the rasterizer skipped edge-on triangles
            planes[k] = {std::bit_cast<float>(~uint32_t(keys[k] >> 32)), -(uy * vz - uz * vy) / nz,
                         -(uz * vx - ux * vz) / nz};
        }
    });
}

}  // namespace

size_t filter_visible(uint8_t* in, const double* points, size_t count, size_t stride, const Mat4& mvp, int width,
                      int height, const VisibilityMesh& mesh, double eps, VisibilityMethod method,
                      size_t* rays_cast) {
    auto finish = [&](size_t rays) {
        if (rays_cast) *rays_cast = rays;
        size_t n = 0;
        for (size_t i = 0; i < count; ++i) n += in[i];
        return n;
    };
    auto all_rays = [&] {
        return finish(cast_rays(in, 1, points, count, stride, mvp, width, height, *mesh.bvh, eps));
    };
    if (method == VisibilityMethod::Rays || mesh.n_triangles == 0 || width > 32000 || height > 32000)
        return all_rays();
    size_t n_cand = 0;
    for (size_t i = 0; i < count; ++i) n_cand += in[i] != 0;
    // Few candidates: rays are cheaper than rasterizing the mesh.
    if (n_cand < 1024 || n_cand < mesh.n_triangles / 32) return all_rays();

    // Project the mesh; a vertex at or behind the eye plane has no window
    // position (its triangles would need clipping): rays then.
    // Buffer pixels of kScale x kScale view pixels where triangles are much
    // smaller than pixels (the mesh's screen box from every 64th vertex): half
    // the rasterizer's work there, for more rays; full resolution otherwise.
    double sx0 = 1e300, sy0 = 1e300, sx1 = -1e300, sy1 = -1e300;
    for (size_t i = 0; i < mesh.n_points; i += 64) {
        const Clip c = clip_of(mvp, mesh.points + 3 * i);
        if (!(c.w > 0)) return all_rays();
        const double x = std::clamp(c.x / c.w, -1.0, 1.0), y = std::clamp(c.y / c.w, -1.0, 1.0);
        sx0 = std::min(sx0, x), sx1 = std::max(sx1, x), sy0 = std::min(sy0, y), sy1 = std::max(sy1, y);
    }
    const double screen_area = 0.25 * (sx1 - sx0) * width * (sy1 - sy0) * height;
    const int kScale = double(mesh.n_triangles) > 2.0 * screen_area ? 2 : 1;
    const int bw = (width + kScale - 1) / kScale, bh = (height + kScale - 1) / kScale;
    const double wh = 0.5 * width / kScale, hh = 0.5 * height / kScale;
    // floor(v) clamped to [-1, 32766] (truncation is floor for v >= 0; no libm call).
    auto center_index = [](double v) { return v >= 0.0 ? int16_t(std::min(v, 32766.0)) : int16_t(-1); };
    thread_local Scratch scratch;  // reused: no page faults on every lasso
    Projected* pv = scratch.projected(mesh.n_points);
    std::atomic<bool> behind{false};
    parallel_for_ranges(mesh.n_points, 16384, [&](size_t b, size_t e) {
        bool bad = false;
        for (size_t i = b; i < e; ++i) {
            const Clip c = clip_of(mvp, mesh.points + 3 * i);
            bad |= !(c.w > 0);
            const double iw = 1.0 / c.w, x = (c.x * iw + 1.0) * wh, y = (1.0 - c.y * iw) * hh;
            pv[i] = {float(x), float(y), float((c.w - c.z) * iw), center_index(x - 0.5), center_index(y - 0.5)};
        }
        if (bad) behind = true;
    });
    if (behind) return all_rays();

    // The region: the 2x2 pixel centers around every candidate inside the view.
    std::mutex box_mutex;
    int bx0 = 32767, by0 = 32767, bx1 = -1, by1 = -1;
    const bool mesh_points = points == mesh.points && stride == 3;
    parallel_for_ranges(count, 16384, [&](size_t b, size_t e) {
        int x0 = 32767, y0 = 32767, x1 = -1, y1 = -1;
        for (size_t i = b; i < e; ++i) {
            if (!in[i]) continue;
            int cx, cy;
            if (mesh_points) {
                cx = pv[i].cx, cy = pv[i].cy;
            } else {
                const Clip c = clip_of(mvp, points + i * stride);
                cx = center_index((c.x / c.w + 1.0) * wh - 0.5), cy = center_index((1.0 - c.y / c.w) * hh - 0.5);
            }
            x0 = std::min(x0, cx), x1 = std::max(x1, cx), y0 = std::min(y0, cy), y1 = std::max(y1, cy);
        }
        std::lock_guard lock(box_mutex);
        bx0 = std::min(bx0, x0), bx1 = std::max(bx1, x1), by0 = std::min(by0, y0), by1 = std::max(by1, y1);
    });
    const Region r{std::clamp(bx0, 0, bw - 1), std::clamp(by0, 0, bh - 1), std::clamp(bx1 + 1, 0, bw - 1),
                   std::clamp(by1 + 1, 0, bh - 1)};

    uint64_t* keys = scratch.keys(r.size());
    parallel_for_ranges(r.size(), 65536, [&](size_t b, size_t e) { std::fill(keys + b, keys + e, kEmpty); });
    rasterize(keys, r, pv, mesh.triangles, mesh.n_triangles);
    Plane* planes = scratch.planes(r.size());
    planes_of(planes, keys, r, pv, mesh.triangles);

    // Verdicts from the 2x2 planes extrapolated to each candidate, in rd
    // units: band = eps along the viewing line at the candidate. The viewing
    // line through p runs towards the homogeneous point E = inv(mvp) (0,0,1,0)
    // (the eye); d(z_ndc)/ds = 1 / (w |e - e_w p|) for object distance s.
    Mat4 inv;
    invert(mvp, inv);
    const double ex = inv[8], ey = inv[9], ez = inv[10], ew = inv[11];
    const size_t row = r.width();
    parallel_for_ranges(count, 16384, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            if (!in[i]) continue;
            const double* p = points + i * stride;
            const Clip c = clip_of(mvp, p);
            const double iw = 1.0 / c.w, rdv = (c.w - c.z) * iw;
            if (!(rdv >= 0.0 && rdv <= 2.0)) {  // outside the depth range
                in[i] = 0;
                continue;
            }
            const double fx = (c.x * iw + 1.0) * wh - 0.5, fy = (1.0 - c.y * iw) * hh - 0.5;
            if (!(fx >= r.x0 && fx < r.x1 && fy >= r.y0 && fy < r.y1)) {  // the view's border
                in[i] = kNeedsRay;
                continue;
            }
            const double dx = ex - ew * p[0], dy = ey - ew * p[1], dz = ez - ew * p[2];
            const double band = eps / (c.w * std::sqrt(dx * dx + dy * dy + dz * dz));
            const int i0 = int(fx), j0 = int(fy);
            const double ox = fx - i0, oy = fy - j0;
            const Plane* q = &planes[size_t(j0 - r.y0) * row + size_t(i0 - r.x0)];
            bool visible = true, hidden = true;
            for (int k = 0; k < 4; ++k) {
                const Plane& pl = q[(k >> 1) * row + size_t(k & 1)];
                const double sx = ox - (k & 1), sy = oy - (k >> 1);
                const double d = pl.rd + pl.gx * sx + pl.gy * sy - rdv;  // > 0: in front
                // Extrapolation error grows with the slope and the distance (facets, curvature).
                const double slack = 0.2 * (std::fabs(pl.gx * sx) + std::fabs(pl.gy * sy));
                visible &= pl.rd >= 0 && d <= band + slack;
                hidden &= pl.rd >= 0 && d > 2.0 * band + slack;
            }
            in[i] = visible ? 1 : hidden ? 0 : kNeedsRay;
        }
    });
    return finish(cast_rays(in, kNeedsRay, points, count, stride, mvp, width, height, *mesh.bvh, eps));
}

}  // namespace of::sel

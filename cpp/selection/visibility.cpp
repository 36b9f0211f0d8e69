#include "openflipper/selection/visibility.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "openflipper/selection/lasso.h"
#include "openflipper/selection/mesh_bvh.h"
#include "openflipper/selection/visibility_rays.h"

namespace of::sel {

namespace {

constexpr uint8_t kNeedsRay = 2;
constexpr uint64_t kEmpty = ~uint64_t(0);

// Window position (buffer pixels) and rd = 1 - z_ndc (2 at the near plane,
// 0 at the far plane): rd is affine in window space, like z_ndc, and as a
// float it is finest far from the near plane, where a perspective's z_ndc is
// coarsest.
// Their pixel centers left/above, floor(x - 0.5) and floor(y - 0.5) clamped
// to [-1, 32766], are packed apart (pack()) for the rasterizer's first test.
struct Projected {
    float x, y, rd;
};
// The front triangle's rd at a pixel center and its window-space gradient;
// rd < 0: no triangle. 16 bytes: a row's two neighbours are one 32-byte read.
struct Plane {
    // cppcheck-suppress unusedStructMember ; read as SSE lanes (judge) and by the scalar fallback
    float rd, gx, gy, pad;
};
// A candidate as the judge sees it: buffer position, rd, and eps in rd units.
struct Sample {
    float x, y, rd, band;
};

// Per-thread scratch, grown on demand and kept (no page faults, no zeroing per call).
class Scratch {
public:
    Projected* projected(size_t n) { return grow(projected_, n); }
    uint32_t* centers(size_t n) { return grow(centers_, n); }
    float* bands(size_t n) { return grow(bands_, n); }
    uint64_t* keys(size_t n) { return grow(keys_, n); }
    Plane* planes(size_t n) { return grow(planes_, n); }

private:
    template <class T>
    static T* grow(std::vector<T>& v, size_t n) {
        if (v.size() < n) v.resize(n);
        return v.data();
    }
    std::vector<Projected> projected_;
    std::vector<uint32_t> centers_;
    std::vector<float> bands_;
    std::vector<uint64_t> keys_;
    std::vector<Plane> planes_;
};

// Pixels [x0, x1] x [y0, y1] (inclusive) of the buffer.
struct Region {
    int x0, y0, x1, y1;
    size_t width() const { return size_t(x1 - x0 + 1); }
    size_t size() const { return width() * size_t(y1 - y0 + 1); }
};

// The screen box of candidates' pixel centers, merged over threads.
struct Box {
    int x0 = 32767, y0 = 32767, x1 = -1, y1 = -1;
    void add(int cx, int cy) { x0 = std::min(x0, cx), x1 = std::max(x1, cx), y0 = std::min(y0, cy), y1 = std::max(y1, cy); }
    void add(const Box& b) { x0 = std::min(x0, b.x0), x1 = std::max(x1, b.x1), y0 = std::min(y0, b.y0), y1 = std::max(y1, b.y1); }
};

// floor(v) clamped to [-1, 32766] (NaN: -1), branch-free and without libm.
inline int16_t center_index(double v) {
    const double c = std::min(32766.0, std::max(-1.0, v));
    const int t = int(c);  // truncation: floor, but for c in (-1, 0)
    return int16_t(t - (double(t) > c));
}
inline uint32_t pack(int16_t cx, int16_t cy) { return uint32_t(uint16_t(cx)) | uint32_t(uint16_t(cy)) << 16; }

// The depth buffer's geometry: kScale x kScale view pixels per buffer pixel.
struct Buffer {
    int scale, bw, bh;
    double wh, hh;  // half the buffer's size
};

// Depth buffer of the triangles over `r`: each pixel center keeps the front
// triangle (largest rd in [0, 2]), as a 64-bit key (inverted rd bits, then the
// triangle: ties go to the lower index) set by atomic min, so threads may
// share pixels and the result does not depend on their order. Most triangles
// are sub-pixel and hold no pixel center: the packed centers (4 bytes per
// vertex, cache-resident) reject them before the positions are read.
void rasterize(uint64_t* keys, const Region& r, const Projected* pv, const uint32_t* centers, const uint32_t* tris,
               size_t n_tris) {
    const size_t row = r.width();
    parallel_for_ranges(n_tris, 16384, [&](size_t b, size_t e) {
        const Region rr = r;
        const uint32_t* const tri = tris;  // locals: no reloads after the atomic stores
        const uint32_t* const cen = centers;
        uint64_t* const buffer = keys;
        for (size_t t = b; t < e; ++t) {
            const uint32_t ca = cen[tri[3 * t]], cb = cen[tri[3 * t + 1]], cc = cen[tri[3 * t + 2]];
            // No pixel center inside when all three share a column or a row of centers.
            const uint32_t same = (ca ^ cb) | (ca ^ cc);
            if (!(same & 0xffffu) || !(same >> 16)) continue;
            const int ax = int16_t(ca), bx = int16_t(cb), cx = int16_t(cc);
            const int ay = int16_t(ca >> 16), by = int16_t(cb >> 16), cy = int16_t(cc >> 16);
            // Pixel centers inside the triangle's box, by integers.
            const int ix0 = std::max(std::min({ax, bx, cx}) + 1, rr.x0), ix1 = std::min(std::max({ax, bx, cx}), rr.x1);
            const int iy0 = std::max(std::min({ay, by, cy}) + 1, rr.y0), iy1 = std::min(std::max({ay, by, cy}), rr.y1);
            if ((ix0 > ix1) | (iy0 > iy1)) continue;
            Projected A = pv[tri[3 * t]], B = pv[tri[3 * t + 1]], C = pv[tri[3 * t + 2]];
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
                    std::atomic_ref<uint64_t> slot(buffer[size_t(iy - rr.y0) * row + size_t(ix - rr.x0)]);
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
                planes[k] = {-1.0f, 0.0f, 0.0f, 0.0f};
                continue;
            }
            const size_t t = size_t(keys[k] & 0xffffffffu);
            const Projected &A = pv[tris[3 * t]], &B = pv[tris[3 * t + 1]], &C = pv[tris[3 * t + 2]];
            const float ux = B.x - A.x, uy = B.y - A.y, uz = B.rd - A.rd;
            const float vx = C.x - A.x, vy = C.y - A.y, vz = C.rd - A.rd;
            const float nz = ux * vy - uy * vx;  // != 0: the rasterizer skipped edge-on triangles
            planes[k] = {std::bit_cast<float>(~uint32_t(keys[k] >> 32)), -(uy * vz - uz * vy) / nz,
                         -(uz * vx - ux * vz) / nz, 0.0f};
        }
    });
}

// Verdicts from the 2x2 planes around each candidate, extrapolated to it
// (rd units): visible when all 4 are at most band in front, hidden when all
// are more than 2 band in front (each plus a slope-proportional slack for
// facets and curvature), else (silhouettes, steps, grazing surfaces, the
// buffer's border, a band too thin for float depths) kNeedsRay.
template <class SampleOf>
void judge(uint8_t* in, size_t count, const Region& r, const Plane* planes, SampleOf&& sample_of) {
    const size_t row = r.width();
    parallel_for_ranges(count, 16384, [&](size_t b, size_t e) {
        const Region rr = r;  // locals: byte stores alias everything
        const Plane* const buffer = planes;
        uint8_t* const verdict = in;
        const SampleOf sample = sample_of;
        for (size_t i = b; i < e; ++i) {
            if (!verdict[i]) continue;
            const Sample s = sample(i);
            if (!(s.rd >= 0.0f && s.rd <= 2.0f)) {  // outside the depth range (NaN included)
                verdict[i] = 0;
                continue;
            }
            const float fx = s.x - 0.5f, fy = s.y - 0.5f;
            // the buffer's border; a band under ~2^-16 of rd is too thin for float depths
            if (!(fx >= float(rr.x0) && fx < float(rr.x1) && fy >= float(rr.y0) && fy < float(rr.y1)) ||
                !(s.band > s.rd * 1.5e-5f)) {
                verdict[i] = kNeedsRay;
                continue;
            }
            const int i0 = int(fx), j0 = int(fy);
            const float ox = fx - float(i0), oy = fy - float(j0);
            const Plane* q = &buffer[size_t(j0 - rr.y0) * row + size_t(i0 - rr.x0)];
#if defined(__SSE2__)
            // The 4 planes as lanes (rows of the 2x2 block are 32-byte reads), same float steps as below.
            __m128 rd = _mm_loadu_ps(&q->rd), gx = _mm_loadu_ps(&q[1].rd), gy = _mm_loadu_ps(&q[row].rd),
                   pad = _mm_loadu_ps(&q[row + 1].rd);  // one plane each, until transposed
            _MM_TRANSPOSE4_PS(rd, gx, gy, pad);
            const __m128 gsx = _mm_mul_ps(gx, _mm_sub_ps(_mm_set1_ps(ox), _mm_setr_ps(0, 1, 0, 1)));
            const __m128 gsy = _mm_mul_ps(gy, _mm_sub_ps(_mm_set1_ps(oy), _mm_setr_ps(0, 0, 1, 1)));
            const __m128 d = _mm_sub_ps(_mm_add_ps(_mm_add_ps(rd, gsx), gsy), _mm_set1_ps(s.rd));
            const __m128 abs = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
            const __m128 slack = _mm_mul_ps(_mm_set1_ps(0.2f), _mm_add_ps(_mm_and_ps(gsx, abs), _mm_and_ps(gsy, abs)));
            const __m128 present = _mm_cmpge_ps(rd, _mm_setzero_ps());
            const int vis = _mm_movemask_ps(_mm_and_ps(present, _mm_cmple_ps(d, _mm_add_ps(_mm_set1_ps(s.band), slack))));
            const int hid = _mm_movemask_ps(_mm_and_ps(present, _mm_cmpgt_ps(d, _mm_add_ps(_mm_set1_ps(2.0f * s.band), slack))));
            const bool visible = vis == 15, hidden = hid == 15;
#else
            const Plane* pl[4] = {q, q + 1, q + row, q + row + 1};
            bool visible = true, hidden = true;
            for (int k = 0; k < 4; ++k) {
                const float sx = ox - float(k & 1), sy = oy - float(k >> 1);
                const float gsx = pl[k]->gx * sx, gsy = pl[k]->gy * sy;
                const float d = pl[k]->rd + gsx + gsy - s.rd;  // > 0: in front
                // Extrapolation error grows with the slope and the distance (facets, curvature).
                const float slack = 0.2f * (std::fabs(gsx) + std::fabs(gsy));
                const bool present = pl[k]->rd >= 0.0f;
                visible &= present & (d <= s.band + slack);
                hidden &= present & (d > 2.0f * s.band + slack);
            }
#endif
            verdict[i] = visible ? 1 : hidden ? 0 : kNeedsRay;
        }
    });
}

struct Setup {
    const uint8_t* in;         // the candidates (mesh points), or null when a polygon chooses them
    uint8_t* out;              // the candidates' mask, written when a polygon chooses them
    const PolygonTester* poly; // null: `in` gives the candidates
    bool mesh_points;          // the points are the mesh's vertices: bands and box here
};

// Projects the mesh's vertices (buffer positions for the rasterizer) and,
// when the points are the vertices, chooses the candidates (polygon),
// their bands and their box in the same pass. Returns false if a vertex is
// at or behind the eye plane (its triangles would need clipping).
bool project_mesh(Projected* pv, uint32_t* centers, float* bands, Box& box, size_t& n_cand, const VisibilityMesh& mesh,
                  const Mat4& mvp, int width, int height, const Buffer& buf, double eps, const Setup& st) {
    Mat4 inv;
    invert(mvp, inv);
    const double ex = inv[8], ey = inv[9], ez = inv[10], ew = inv[11];
    const double wf = 0.5 * width, hf = 0.5 * height, down = 1.0 / buf.scale;
    std::atomic<bool> behind{false};
    std::atomic<size_t> cand{0};
    const float epsf = float(eps);
    std::mutex box_mutex;
    parallel_for_ranges(mesh.n_points, 16384, [&, ex, ey, ez, ew, wf, hf, down, epsf](size_t b, size_t e) {
        // locals: byte stores would alias everything the loop reads through references
        const Mat4 m = mvp;
        const double* const pts = mesh.points;
        Projected* const out_pv = pv;
        uint32_t* const out_centers = centers;
        float* const out_bands = bands;
        const PolygonTester* const poly = st.poly;
        const uint8_t* const given = st.in;
        uint8_t* const chosen = st.out;
        const bool vertices = st.mesh_points;
        bool bad = false;
        size_t nc = 0;
        Box bx;
        constexpr size_t kBlock = 256;
        uint8_t block[kBlock];  // the polygon's verdicts land here (cannot alias), then one copy
        for (size_t i0 = b; i0 < e; i0 += kBlock) {
            const size_t len = std::min(kBlock, e - i0);
            for (size_t k = 0; k < len; ++k) {
                const size_t i = i0 + k;
                const double* p = pts + 3 * i;
                const Clip c = clip_of(m, p);
                bad |= !(c.w > 0);
                // the window position, as volume_lasso computes it up to rounding
                const double iw = 1.0 / c.w, x = (c.x * iw + 1.0) * wf, y = (1.0 - c.y * iw) * hf;
                const double sx = x * down, sy = y * down;
                const int16_t cx = center_index(sx - 0.5), cy = center_index(sy - 0.5);
                out_pv[i] = {float(sx), float(sy), float((c.w - c.z) * iw)};
                out_centers[i] = pack(cx, cy);
                if (!vertices) continue;
                const bool is_cand = poly ? c.w > 0 && poly->inside(x, y) : given[i] != 0;
                block[k] = is_cand;
                if (!is_cand) continue;
                ++nc;
                bx.add(cx, cy);
                const float dx = float(ex - ew * p[0]), dy = float(ey - ew * p[1]), dz = float(ez - ew * p[2]);
                out_bands[i] = epsf / (float(c.w) * std::sqrt(dx * dx + dy * dy + dz * dz));
            }
            if (vertices && poly) std::copy(block, block + len, chosen + i0);
        }
        if (bad) behind = true;
        cand += nc;
        std::lock_guard lock(box_mutex);
        box.add(bx);
    });
    n_cand = cand;
    return !behind;
}

size_t count_set(const uint8_t* in, size_t count) {
    size_t n = 0;
    for (size_t i = 0; i < count; ++i) n += in[i] != 0;
    return n;
}

// Both entry points: `in` holds the candidates, or st.poly chooses them
// (then `in` is written; mesh points only).
size_t visibility(uint8_t* in, const double* points, size_t count, size_t stride, const Mat4& mvp, int width,
                  int height, const VisibilityMesh& mesh, double eps, VisibilityMethod method, size_t* rays_cast,
                  const PolygonTester* poly) {
    auto finish = [&](size_t rays) {
        if (rays_cast) *rays_cast = rays;
        return count_set(in, count);
    };
    auto all_rays = [&] {
        return finish(cast_rays(in, 1, points, count, stride, mvp, width, height, *mesh.bvh, eps));
    };
    const bool mesh_points = points == mesh.points && stride == 3 && count == mesh.n_points;
    auto choose = [&] {  // the polygon's candidates, where the fused pass does not choose them
        if (poly) volume_lasso(in, points, count, stride, mvp, width, height, *poly);
        poly = nullptr;
    };
    if (!mesh_points) choose();
    if (method == VisibilityMethod::Rays || mesh.n_triangles == 0 || width > 32000 || height > 32000) {
        choose();
        return all_rays();
    }
    // Buffer pixels of kScale x kScale view pixels where triangles are much
    // smaller than pixels (the mesh's screen box from every 64th vertex): half
    // the rasterizer's work there, for more rays; full resolution otherwise.
    double sx0 = 1e300, sy0 = 1e300, sx1 = -1e300, sy1 = -1e300;
    for (size_t i = 0; i < mesh.n_points; i += 64) {
        const Clip c = clip_of(mvp, mesh.points + 3 * i);
        if (!(c.w > 0)) {
            choose();
            return all_rays();
        }
        const double x = std::clamp(c.x / c.w, -1.0, 1.0), y = std::clamp(c.y / c.w, -1.0, 1.0);
        sx0 = std::min(sx0, x), sx1 = std::max(sx1, x), sy0 = std::min(sy0, y), sy1 = std::max(sy1, y);
    }
    const double screen_area = 0.25 * (sx1 - sx0) * width * (sy1 - sy0) * height;
    Buffer buf;
    buf.scale = double(mesh.n_triangles) > 2.0 * screen_area ? 2 : 1;
    buf.bw = (width + buf.scale - 1) / buf.scale, buf.bh = (height + buf.scale - 1) / buf.scale;
    buf.wh = 0.5 * width / buf.scale, buf.hh = 0.5 * height / buf.scale;
    if (!poly && !mesh_points) {  // few candidates: rays are cheaper than rasterizing the mesh
        const size_t n = count_set(in, count);
        if (n < 1024 || n < mesh.n_triangles / 32) return all_rays();
    }

    thread_local Scratch scratch;
    Projected* pv = scratch.projected(mesh.n_points);
    uint32_t* centers = scratch.centers(mesh.n_points);
    float* bands = scratch.bands(mesh_points ? mesh.n_points : 0);
    Box box;
    size_t n_cand = 0;
    const Setup st{in, in, poly, mesh_points};
    const bool front = project_mesh(pv, centers, bands, box, n_cand, mesh, mvp, width, height, buf, eps, st);
    if (!front) return all_rays();
    if (mesh_points && (n_cand < 1024 || n_cand < mesh.n_triangles / 32)) return all_rays();

    Mat4 inv;
    invert(mvp, inv);
    const double ex = inv[8], ey = inv[9], ez = inv[10], ew = inv[11];
    // Other points: their band from the viewing line through p, which runs
    // towards the homogeneous point E = inv(mvp) (0,0,1,0) (the eye):
    // d(z_ndc)/ds = 1 / (w |e - e_w p|) for object distance s.
    auto other_sample = [&](size_t i) {
        const double* p = points + i * stride;
        const Clip c = clip_of(mvp, p);
        const double iw = 1.0 / c.w;
        const double dx = ex - ew * p[0], dy = ey - ew * p[1], dz = ez - ew * p[2];
        return Sample{float((c.x * iw + 1.0) * buf.wh), float((1.0 - c.y * iw) * buf.hh), float((c.w - c.z) * iw),
                      float(eps / (c.w * std::sqrt(dx * dx + dy * dy + dz * dz)))};
    };
    if (!mesh_points) {
        std::mutex box_mutex;
        parallel_for_ranges(count, 16384, [&](size_t b, size_t e) {
            Box bx;
            for (size_t i = b; i < e; ++i) {
                if (!in[i]) continue;
                const Sample s = other_sample(i);
                bx.add(center_index(s.x - 0.5), center_index(s.y - 0.5));
            }
            std::lock_guard lock(box_mutex);
            box.add(bx);
        });
    }
    // The region: the 2x2 pixel centers around every candidate inside the view.
    const Region r{std::clamp(box.x0, 0, buf.bw - 1), std::clamp(box.y0, 0, buf.bh - 1),
                   std::clamp(box.x1 + 1, 0, buf.bw - 1), std::clamp(box.y1 + 1, 0, buf.bh - 1)};
    uint64_t* keys = scratch.keys(r.size());
    parallel_for_ranges(r.size(), 65536, [&](size_t b, size_t e) { std::fill(keys + b, keys + e, kEmpty); });
    rasterize(keys, r, pv, centers, mesh.triangles, mesh.n_triangles);
    Plane* planes = scratch.planes(r.size());
    planes_of(planes, keys, r, pv, mesh.triangles);
    if (mesh_points)
        judge(in, count, r, planes, [pv, bands](size_t i) { return Sample{pv[i].x, pv[i].y, pv[i].rd, bands[i]}; });
    else
        judge(in, count, r, planes, other_sample);
    return finish(cast_rays(in, kNeedsRay, points, count, stride, mvp, width, height, *mesh.bvh, eps));
}

}  // namespace

size_t filter_visible(uint8_t* in, const double* points, size_t count, size_t stride, const Mat4& mvp, int width,
                      int height, const VisibilityMesh& mesh, double eps, VisibilityMethod method,
                      size_t* rays_cast) {
    return visibility(in, points, count, stride, mvp, width, height, mesh, eps, method, rays_cast, nullptr);
}

size_t surface_lasso(uint8_t* out, const double* points, size_t count, size_t stride, const Mat4& mvp, int width,
                     int height, const double* polygon, size_t polygon_count, const VisibilityMesh& mesh, double eps,
                     VisibilityMethod method, size_t* rays_cast) {
    const PolygonTester tester(polygon, polygon_count);
    return visibility(out, points, count, stride, mvp, width, height, mesh, eps, method, rays_cast, &tester);
}

}  // namespace of::sel

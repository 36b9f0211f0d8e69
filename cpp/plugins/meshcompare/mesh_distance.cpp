#include "openflipper/plugins/meshcompare/mesh_distance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace of::compare {

Surface make_surface(algo::TriangleSoup soup) {
    Surface s;
    s.soup = std::move(soup);
    const auto& P = s.soup.points;
    s.vertex_normals.assign(P.size(), Vec3(0, 0, 0));
    std::vector<uint8_t> used(P.size(), 0);
    s.area_cdf.resize(s.soup.tris.size());
    double sum = 0;
    for (size_t t = 0; t < s.soup.tris.size(); ++t) {
        const auto& [a, b, c] = s.soup.tris[t];
        // The unnormalised cross product weights each face by its area.
        Vec3 n = OpenMesh::cross(P[size_t(b)] - P[size_t(a)], P[size_t(c)] - P[size_t(a)]);
        s.area_cdf[t] = sum += 0.5 * n.norm();
        for (int32_t v : s.soup.tris[t]) s.vertex_normals[size_t(v)] += n, used[size_t(v)] = 1;
    }
    for (auto& n : s.vertex_normals) {
        double l = n.norm();
        if (l > 0) n /= l;
    }
    for (size_t v = 0; v < P.size(); ++v)
        if (used[v]) s.used_vertices.push_back(int32_t(v));
    s.tree.build(P, s.soup.tris);
    return s;
}

namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
    // atan2 of |a x b| and a.b is accurate near 0 and 180 degrees.
    return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b)) * 180.0 / std::numbers::pi;
}

Vec3 interpolate(const std::vector<Vec3>& N, const std::array<int32_t, 3>& t, double u, double v) {
    return (1 - u - v) * N[size_t(t[0])] + u * N[size_t(t[1])] + v * N[size_t(t[2])];
}

// Samples [b, e) of `from`: used vertices first, then random points drawn
// from an RNG seeded per block, so every block is reproducible on its own.
void make_block(const Surface& from, size_t b, size_t e, uint64_t seed, size_t block_id, std::vector<Vec3>& pts,
                std::vector<Vec3>& nrm) {
    pts.clear(), nrm.clear();
    const size_t nv = from.used_vertices.size();
    const auto& P = from.soup.points;
    for (size_t i = b; i < std::min(e, nv); ++i) {
        size_t v = size_t(from.used_vertices[i]);
        pts.push_back(P[v]), nrm.push_back(from.vertex_normals[v]);
    }
    if (e <= nv || from.area_cdf.empty() || from.area_cdf.back() <= 0) return;
    std::seed_seq sq{uint32_t(seed), uint32_t(seed >> 32), uint32_t(block_id), uint32_t(block_id >> 32)};
    std::mt19937_64 rng(sq);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const double total = from.area_cdf.back();
    for (size_t i = std::max(b, nv); i < e; ++i) {
        size_t t = size_t(std::upper_bound(from.area_cdf.begin(), from.area_cdf.end(), U(rng) * total) - from.area_cdf.begin());
        t = std::min(t, from.area_cdf.size() - 1);
        // Uniform on the triangle: the square-root trick (Osada et al. 2002).
        double r1 = std::sqrt(U(rng)), r2 = U(rng);
        double u = r1 * (1 - r2), v = r1 * r2;
        const auto& tri = from.soup.tris[t];
        pts.push_back(interpolate(P, tri, u, v));
        Vec3 n = interpolate(from.vertex_normals, tri, u, v);
        double l = n.norm();
        nrm.push_back(l > 0 ? n / l : n);
    }
}

}  // namespace

Directed directed_distance(const Surface& from, const Surface& to, size_t samples, uint64_t seed, Progress& progress) {
    // A surface without area (all faces degenerate) has its vertices only.
    const bool has_area = !from.area_cdf.empty() && from.area_cdf.back() > 0;
    const size_t n = from.used_vertices.size() + (has_area ? samples : 0);
    const size_t block = size_t(1) << 15;
    std::vector<Vec3> pts, nrm;
    std::vector<double> dist(block), angle(block);
    Directed out;
    double sum = 0, sum2 = 0, asum = 0;
    for (size_t b = 0; b < n; b += block) {
        progress.check_cancel();
        progress.report(double(b) / double(n), "distances");
        const size_t e = std::min(n, b + block);
        make_block(from, b, e, seed, b / block, pts, nrm);
        tbb::parallel_for(tbb::blocked_range<size_t>(0, e - b, 256), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t i = r.begin(); i < r.end(); ++i) {
                auto hit = to.tree.closest(pts[i]);
                if (hit.triangle < 0) {  // only for non-finite input coordinates
                    dist[i] = std::numeric_limits<double>::quiet_NaN(), angle[i] = 0;
                    continue;
                }
                Vec3 nq = interpolate(to.vertex_normals, to.soup.tris[size_t(hit.triangle)], hit.u, hit.v);
                dist[i] = std::sqrt(hit.dist2);
                angle[i] = nq.sqrnorm() > 0 && nrm[i].sqrnorm() > 0 ? angle_deg(nrm[i], nq) : 0.0;
            }
        });
        // Summed in order: the same numbers on every run.
        for (size_t i = 0; i < e - b; ++i) {
            out.max = std::max(out.max, dist[i]), out.normal_max = std::max(out.normal_max, angle[i]);
            sum += dist[i], sum2 += dist[i] * dist[i], asum += angle[i];
        }
    }
    out.count = n;
    if (n) out.mean = sum / double(n), out.rms = std::sqrt(sum2 / double(n)), out.normal_mean = asum / double(n);
    return out;
}

}  // namespace of::compare

#include "openflipper/types/bspline_tessellate.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <string>
#include <unordered_map>

#include "openflipper/core/errors.h"

namespace of {

namespace {

void check_tolerance(double tol) {
    if (!(std::isfinite(tol) && tol > 0)) throw InvalidInput("tolerance must be finite and positive, got " + std::to_string(tol));
}

double norm3(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Segments for a span of length h whose second derivative is at most M.
int segments_for(double h, double M, double tol) {
    if (!(M > 0)) return 1;
    double step = std::sqrt(8.0 * tol / M);
    double n = std::ceil(h / step);
    return int(std::clamp(n, 1.0, double(kMaxSegmentsPerSpan)));
}

// Non-empty spans [U[k], U[k+1]] of the domain.
std::vector<std::pair<double, double>> spans_of(const std::vector<double>& U, int p) {
    std::vector<std::pair<double, double>> out;
    for (size_t k = size_t(p); k + size_t(p) + 1 < U.size(); ++k)
        if (U[k + 1] > U[k]) out.emplace_back(U[k], U[k + 1]);
    return out;
}

std::vector<double> subdivide(const std::vector<std::pair<double, double>>& spans, const std::vector<int>& segments) {
    std::vector<double> t;
    for (size_t s = 0; s < spans.size(); ++s)
        for (int i = 0; i < segments[s]; ++i) t.push_back(spans[s].first + (spans[s].second - spans[s].first) * i / segments[s]);
    t.push_back(spans.back().second);
    return t;
}

constexpr int kProbes = 5;  // second-derivative samples per span and direction

}  // namespace

std::vector<double> curve_parameters(const BSplineCurve& c, double tol) {
    check_tolerance(tol);
    c.validate();
    auto spans = spans_of(c.knots, c.degree);
    std::vector<double> probe;
    for (auto [a, b] : spans)
        for (int i = 0; i < kProbes; ++i) probe.push_back(a + (b - a) * (i + 0.5) / kProbes);
    std::vector<double> d(probe.size() * 9);
    derivatives(c, probe, 2, d.data());
    std::vector<int> segments(spans.size());
    for (size_t s = 0; s < spans.size(); ++s) {
        double M = 0;
        for (int i = 0; i < kProbes; ++i) M = std::max(M, norm3(&d[(s * kProbes + size_t(i)) * 9 + 6]));
        segments[s] = segments_for(spans[s].second - spans[s].first, M, tol);
    }
    return subdivide(spans, segments);
}

std::pair<std::vector<double>, std::vector<double>> surface_parameters(const BSplineSurface& s, double tol) {
    check_tolerance(tol);
    s.validate();
    auto su = spans_of(s.knots_u, s.degree_u), sv = spans_of(s.knots_v, s.degree_v);
    std::vector<double> pu, pv;  // probes: every pair of a u probe and a v probe
    for (auto [a, b] : su)
        for (int i = 0; i < kProbes; ++i) pu.push_back(a + (b - a) * (i + 0.5) / kProbes);
    for (auto [a, b] : sv)
        for (int i = 0; i < kProbes; ++i) pv.push_back(a + (b - a) * (i + 0.5) / kProbes);
    std::vector<double> u(pu.size() * pv.size()), v(u.size());
    for (size_t i = 0; i < pu.size(); ++i)
        for (size_t j = 0; j < pv.size(); ++j) u[i * pv.size() + j] = pu[i], v[i * pv.size() + j] = pv[j];
    std::vector<double> d(u.size() * 27);
    derivatives(s, u, v, 2, d.data());
    // With 2 h_u h_v |S_uv| <= (h_u^2 + h_v^2) |S_uv| the bilinear error bound
    // splits into a u part (|S_uu| + |S_uv|) and a v part (|S_vv| + |S_uv|).
    std::vector<double> Mu(su.size(), 0.0), Mv(sv.size(), 0.0);
    for (size_t i = 0; i < pu.size(); ++i)
        for (size_t j = 0; j < pv.size(); ++j) {
            const double* D = &d[(i * pv.size() + j) * 27];
            double uu = norm3(D + 18), vv = norm3(D + 6), uv = norm3(D + 12);
            Mu[i / kProbes] = std::max(Mu[i / kProbes], 2 * (uu + uv));
            Mv[j / kProbes] = std::max(Mv[j / kProbes], 2 * (vv + uv));
        }
    std::vector<int> nu(su.size()), nv(sv.size());
    for (size_t i = 0; i < su.size(); ++i) nu[i] = segments_for(su[i].second - su[i].first, Mu[i], tol);
    for (size_t j = 0; j < sv.size(); ++j) nv[j] = segments_for(sv[j].second - sv[j].first, Mv[j], tol);
    return {subdivide(su, nu), subdivide(sv, nv)};
}

MeshArrays tessellate(const BSplineSurface& s, const std::vector<double>& u, const std::vector<double>& v) {
    const size_t nu = u.size(), nv = v.size();
    if (nu < 2 || nv < 2) throw InvalidInput("tessellate: at least 2 parameters per direction needed");
    std::vector<double> pts(nu * nv * 3), nrm(nu * nv * 3), gu(nu * nv), gv(nu * nv);
    evaluate_grid(s, u, v, pts.data());
    for (size_t i = 0; i < nu; ++i)
        for (size_t j = 0; j < nv; ++j) gu[i * nv + j] = u[i], gv[i * nv + j] = v[j];
    normals(s, gu, gv, nrm.data());
    MeshArrays grid;
    grid.points.assign(pts.begin(), pts.end());
    grid.vertex_normals = std::move(nrm);
    grid.face_offsets.push_back(0);
    auto same = [&](size_t a, size_t b) {
        return pts[3 * a] == pts[3 * b] && pts[3 * a + 1] == pts[3 * b + 1] && pts[3 * a + 2] == pts[3 * b + 2];
    };
    auto tri = [&](size_t a, size_t b, size_t c) {
        if (same(a, b) || same(b, c) || same(a, c)) return;
        for (size_t x : {a, b, c}) grid.face_indices.push_back(uint32_t(x));
        grid.face_offsets.push_back(uint32_t(grid.face_indices.size()));
    };
    for (size_t i = 0; i + 1 < nu; ++i)
        for (size_t j = 0; j + 1 < nv; ++j) {
            size_t a = i * nv + j, b = (i + 1) * nv + j, c = (i + 1) * nv + j + 1, d = i * nv + j + 1;
            tri(a, b, c);
            tri(a, c, d);
        }
    MeshArrays out;
    append_welded(out, grid);
    return out;
}

MeshArrays tessellate(const BSplineSurface& s, double tolerance) {
    auto [u, v] = surface_parameters(s, tolerance);
    return tessellate(s, u, v);
}

void append_welded(MeshArrays& a, const MeshArrays& b) {
    struct Key {
        std::array<uint64_t, 3> bits;
        bool operator==(const Key&) const = default;
    };
    struct Hash {
        size_t operator()(const Key& k) const { return size_t(k.bits[0] * 0x9E3779B97F4A7C15ull ^ (k.bits[1] + 0x632BE59BD9B4E019ull) * 31 ^ k.bits[2]); }
    };
    auto key = [](const double* p) {
        // +0.0 and -0.0 are one point
        return Key{{std::bit_cast<uint64_t>(p[0] + 0.0), std::bit_cast<uint64_t>(p[1] + 0.0), std::bit_cast<uint64_t>(p[2] + 0.0)}};
    };
    std::unordered_map<Key, uint32_t, Hash> index;
    for (size_t i = 0; i < a.n_vertices(); ++i) index.emplace(key(&a.points[3 * i]), uint32_t(i));
    std::vector<uint32_t> map(b.n_vertices());
    for (size_t i = 0; i < b.n_vertices(); ++i) {
        auto [it, fresh] = index.emplace(key(&b.points[3 * i]), uint32_t(a.n_vertices()));
        if (fresh) {
            size_t at = a.points.size();
            a.points.resize(at + 3);
            for (size_t d = 0; d < 3; ++d) a.points[at + d] = b.points[3 * i + d];
            if (!b.vertex_normals.empty())
                a.vertex_normals.insert(a.vertex_normals.end(), b.vertex_normals.begin() + std::ptrdiff_t(3 * i),
                                        b.vertex_normals.begin() + std::ptrdiff_t(3 * i + 3));
        }
        map[i] = it->second;
    }
    if (a.face_offsets.empty()) a.face_offsets.push_back(0);
    for (size_t f = 0; f + 1 < b.face_offsets.size(); ++f) {
        for (uint32_t k = b.face_offsets[f]; k < b.face_offsets[f + 1]; ++k) a.face_indices.push_back(map[b.face_indices[k]]);
        a.face_offsets.push_back(uint32_t(a.face_indices.size()));
    }
}

}  // namespace of

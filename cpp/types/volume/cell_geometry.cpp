#include "openflipper/types/volume/cell_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "openflipper/core/errors.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::volume {

using detail::parallel_for_each;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct V3 {
    double x, y, z;
};
V3 at(const double* p) { return {p[0], p[1], p[2]}; }
V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(const V3& a, const V3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(const V3& a) { return std::sqrt(dot(a, a)); }
double det(const V3& a, const V3& b, const V3& c) { return dot(a, cross(b, c)); }

constexpr const char* kNames[] = {"volume", "radius_ratio", "min_dihedral", "scaled_jacobian"};

// Volume of a cell from its half-faces (normals into the cell): tets from
// the centroid c to each face's fan around the face centroid.
template <class Loops>
double fan_volume(const V3& c, Loops&& for_each_loop) {
    double v6 = 0;
    for_each_loop([&](const V3* loop, size_t n) {
        V3 m{0, 0, 0};
        for (size_t i = 0; i < n; ++i) m = m + loop[i];
        m = (1.0 / double(n)) * m;
        for (size_t i = 0; i < n; ++i) v6 -= det(loop[i] - c, loop[(i + 1) % n] - c, m - c);
    });
    return v6 / 6;
}

}  // namespace

const char* quality_name(Quality q) { return kNames[int(q)]; }

Quality parse_quality(const std::string& name) {
    for (int i = 0; i < 4; ++i)
        if (name == kNames[i]) return Quality(i);
    throw InvalidInput("unknown cell quality '" + name + "' (one of: volume, radius_ratio, min_dihedral, scaled_jacobian)");
}

Quality default_quality(const VolumeMeshObject& vm) {
    if (vm.required_shape() == &tetrahedron()) return Quality::RadiusRatio;
    if (vm.required_shape() == &hexahedron()) return Quality::ScaledJacobian;
    return Quality::Volume;
}

double tet_volume(const double* p0, const double* p1, const double* p2, const double* p3) {
    const V3 a = at(p0);
    return det(at(p1) - a, at(p2) - a, at(p3) - a) / 6;
}

double tet_radius_ratio(const double* p0, const double* p1, const double* p2, const double* p3) {
    const V3 o = at(p0), a = at(p1) - o, b = at(p2) - o, c = at(p3) - o;
    const double v6 = det(a, b, c);
    const double area2 = norm(cross(a, b)) + norm(cross(b, c)) + norm(cross(c, a)) + norm(cross(b - a, c - a));
    const V3 n = dot(a, a) * cross(b, c) + dot(b, b) * cross(c, a) + dot(c, c) * cross(a, b);
    const double denom = area2 * norm(n);
    if (!(denom > 0)) return 0;
    // r = 3V / A = v6 / area2, R = |n| / (2 v6): 3 r / R = 6 v6^2 / (area2 |n|).
    const double ratio = 6 * v6 * v6 / denom;
    return v6 < 0 ? -ratio : ratio;
}

double tet_min_dihedral(const double* p0, const double* p1, const double* p2, const double* p3) {
    const V3 p[4] = {at(p0), at(p1), at(p2), at(p3)};
    V3 n[4];
    for (int k = 0; k < 4; ++k) {
        const V3 a = p[(k + 1) % 4], b = p[(k + 2) % 4], c = p[(k + 3) % 4];
        n[k] = cross(b - a, c - a);
        if (dot(n[k], p[k] - a) > 0) n[k] = -1.0 * n[k];  // outward: away from the opposite vertex
        const double len = norm(n[k]);
        if (!(len > 0)) return 0;
        n[k] = (1 / len) * n[k];
    }
    double min_angle = std::numbers::pi;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            min_angle = std::min(min_angle, std::numbers::pi - std::acos(std::clamp(dot(n[i], n[j]), -1.0, 1.0)));
    return min_angle * 180 / std::numbers::pi;
}

double hex_volume(const double* const p[8]) {
    // det J of the trilinear map is of degree 2 in each parameter: 2 Gauss points per axis are exact.
    static const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
    static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    double v = 0;
    for (double u : g)
        for (double w : g)
            for (double t : g) {
                const double s[3] = {u, w, t};
                V3 d[3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
                for (int i = 0; i < 8; ++i) {
                    double f[3];
                    for (int a = 0; a < 3; ++a) f[a] = corner[i][a] ? s[a] : 1 - s[a];
                    const double sign[3] = {corner[i][0] ? 1.0 : -1.0, corner[i][1] ? 1.0 : -1.0, corner[i][2] ? 1.0 : -1.0};
                    const V3 x = at(p[i]);
                    d[0] = d[0] + (sign[0] * f[1] * f[2]) * x;
                    d[1] = d[1] + (sign[1] * f[0] * f[2]) * x;
                    d[2] = d[2] + (sign[2] * f[0] * f[1]) * x;
                }
                v += det(d[0], d[1], d[2]) / 8;
            }
    return v;
}

double hex_scaled_jacobian(const double* const p[8]) {
    // Corner i's edges to its neighbours, in right-handed order for a positive hex.
    static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
    const auto scaled = [](const V3& a, const V3& b, const V3& c) {
        const double l = norm(a) * norm(b) * norm(c);
        return l > 0 ? det(a, b, c) / l : 0.0;
    };
    V3 x[8];
    for (int i = 0; i < 8; ++i) x[i] = at(p[i]);
    double q = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 8; ++i) q = std::min(q, scaled(x[nb[i][0]] - x[i], x[nb[i][1]] - x[i], x[nb[i][2]] - x[i]));
    const V3 ax = (x[1] + x[2] + x[6] + x[5]) - (x[0] + x[3] + x[7] + x[4]);
    const V3 ay = (x[3] + x[2] + x[6] + x[7]) - (x[0] + x[1] + x[5] + x[4]);
    const V3 az = (x[4] + x[5] + x[6] + x[7]) - (x[0] + x[1] + x[2] + x[3]);
    return std::min(q, scaled(ax, ay, az));
}

std::vector<double> cell_centroids(const VolumeMeshObject& vm) {
    const size_t nc = vm.n_cells();
    std::vector<double> out(3 * nc, 0.0);
    const double* P = vm.points().data();
    if (const CellVertices* cv = vm.cell_vertices()) {
        parallel_for_each(nc, [&](size_t c) {
            const auto v = cv->cell(c);
            for (int32_t i : v)
                for (int a = 0; a < 3; ++a) out[3 * c + size_t(a)] += P[3 * size_t(i) + size_t(a)];
            for (int a = 0; a < 3; ++a) out[3 * c + size_t(a)] /= double(v.size());
        });
        return out;
    }
    IndexArray offsets, verts;
    cell_vertex_sets(*vm.faces(), offsets, verts);
    parallel_for_each(nc, [&](size_t c) {
        const int32_t n = offsets[c + 1] - offsets[c];
        for (int32_t k = offsets[c]; k < offsets[c + 1]; ++k)
            for (int a = 0; a < 3; ++a) out[3 * c + size_t(a)] += P[3 * size_t(verts[size_t(k)]) + size_t(a)];
        for (int a = 0; a < 3; ++a) out[3 * c + size_t(a)] /= double(std::max(n, 1));
    });
    return out;
}

std::vector<double> cell_volumes(const VolumeMeshObject& vm) { return cell_quality(vm, Quality::Volume); }

std::vector<double> cell_quality(const VolumeMeshObject& vm, Quality q) {
    const size_t nc = vm.n_cells();
    std::vector<double> out(nc, kNaN);
    const double* P = vm.points().data();
    const auto pos = [&](int32_t v) { return P + 3 * size_t(v); };
    if (const CellVertices* cv = vm.cell_vertices()) {
        parallel_for_each(nc, [&](size_t c) {
            const auto v = cv->cell(c);
            const CellType t = cv->type(c);
            if (t == CellType::Tetrahedron) {
                const double *a = pos(v[0]), *b = pos(v[1]), *d = pos(v[2]), *e = pos(v[3]);
                if (q == Quality::Volume) out[c] = tet_volume(a, b, d, e);
                if (q == Quality::RadiusRatio) out[c] = tet_radius_ratio(a, b, d, e);
                if (q == Quality::MinDihedral) out[c] = tet_min_dihedral(a, b, d, e);
            } else if (t == CellType::Hexahedron) {
                const double* h[8];
                for (int i = 0; i < 8; ++i) h[i] = pos(v[size_t(i)]);
                if (q == Quality::Volume) out[c] = hex_volume(h);
                if (q == Quality::ScaledJacobian) out[c] = hex_scaled_jacobian(h);
            } else if (q == Quality::Volume) {
                const CellShapeInfo& s = *cell_shape(t);
                V3 centroid{0, 0, 0};
                for (int32_t i : v) centroid = centroid + at(pos(i));
                centroid = (1.0 / double(v.size())) * centroid;
                out[c] = fan_volume(centroid, [&](auto&& fn) {
                    for (int k = 0; k < s.n_faces; ++k) {
                        V3 loop[4];
                        for (int i = 0; i < s.face_size[size_t(k)]; ++i) loop[i] = at(pos(v[s.faces[size_t(k)][size_t(i)]]));
                        fn(loop, size_t(s.face_size[size_t(k)]));
                    }
                });
            }
        });
        return out;
    }
    if (q != Quality::Volume) return out;
    const auto faces = vm.faces();
    const std::vector<double> centroids = cell_centroids(vm);
    parallel_for_each(nc, [&](size_t c) {
        std::vector<V3> loop;
        out[c] = fan_volume(at(&centroids[3 * c]), [&](auto&& fn) {
            for (int32_t h : faces->cell(c)) {
                const size_t n = faces->face_size(size_t(h >> 1));
                loop.resize(n);
                for (size_t i = 0; i < n; ++i) loop[i] = at(pos(faces->halfface_vertex(h, i)));
                fn(loop.data(), n);
            }
        });
    });
    return out;
}

}  // namespace of::volume

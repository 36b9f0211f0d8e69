#include "bspline_drawing.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "openflipper/types/bspline_objects.h"
#include "openflipper/types/bspline_tessellate.h"

namespace of::bspline_draw {

namespace {

bool inside(double u, std::pair<double, double> domain) { return u >= domain.first && u <= domain.second; }

// Index count of a control polygon (n points) or of an n_u x n_v net's rows and columns.
size_t polygon_indices(size_t n) { return n > 1 ? 2 * (n - 1) : 0; }

void append_polygon(std::vector<uint32_t>& lines, uint32_t first, size_t n, uint32_t stride) {
    for (size_t i = 0; i + 1 < n; ++i) {
        lines.push_back(first + uint32_t(i) * stride);
        lines.push_back(first + uint32_t(i + 1) * stride);
    }
}

std::vector<double> picked_points(const DataObject& obj) {
    std::vector<double> out;
    if (auto* c = as_bspline_curve(&obj)) {
        const auto& t = c->selection().parameters;
        out.resize(3 * t.size());
        if (!t.empty()) evaluate(c->curve(), t, out.data());
    } else if (auto* s = as_bspline_surface(&obj)) {
        const auto& uv = s->selection().parameters;
        std::vector<double> u(uv.size() / 2), v(uv.size() / 2);
        for (size_t i = 0; i < u.size(); ++i) u[i] = uv[2 * i], v[i] = uv[2 * i + 1];
        out.resize(3 * u.size());
        if (!u.empty()) evaluate(s->surface(), u, v, out.data());
    }
    return out;
}

}  // namespace

bool is_bspline(const DataObject& obj) { return as_bspline_curve(&obj) || as_bspline_surface(&obj); }

std::vector<Marker> markers(const DataObject& obj) {
    std::vector<Marker> out;
    if (auto* c = as_bspline_curve(&obj)) {
        const auto& k = c->curve().knots;
        auto dom = c->curve().domain();
        for (size_t i = 0; i < k.size(); ++i)
            if (inside(k[i], dom)) out.push_back({0, int64_t(i)});
    } else if (auto* s = as_bspline_surface(&obj)) {
        const BSplineSurface& sf = s->surface();
        const std::vector<double>* knots[2] = {&sf.knots_u, &sf.knots_v};
        std::pair<double, double> doms[2] = {sf.domain_u(), sf.domain_v()};
        for (int d = 0; d < 2; ++d)
            for (size_t i = 0; i < knots[d]->size(); ++i)
                if (inside((*knots[d])[i], doms[d])) out.push_back({d, int64_t(i)});
    }
    return out;
}

std::vector<double> marker_points(const DataObject& obj) {
    std::vector<Marker> ms = markers(obj);
    std::vector<double> out(3 * ms.size());
    if (ms.empty()) return out;
    if (auto* c = as_bspline_curve(&obj)) {
        std::vector<double> t;
        for (const Marker& m : ms) t.push_back(c->curve().knots[size_t(m.knot)]);
        evaluate(c->curve(), t, out.data());
    } else if (auto* s = as_bspline_surface(&obj)) {
        const BSplineSurface& sf = s->surface();
        std::vector<double> u, v;
        for (const Marker& m : ms) {
            u.push_back(m.direction == 0 ? sf.knots_u[size_t(m.knot)] : sf.domain_u().first);
            v.push_back(m.direction == 1 ? sf.knots_v[size_t(m.knot)] : sf.domain_v().first);
        }
        evaluate(sf, u, v, out.data());
    }
    return out;
}

Counts counts(const DataObject& obj) {
    Counts n;
    if (auto* c = as_bspline_curve(&obj)) {
        n.control = c->curve().size();
        n.picked = c->selection().parameters.size();
        n.net_line_indices = polygon_indices(n.control);
    } else if (auto* s = as_bspline_surface(&obj)) {
        const BSplineSurface& sf = s->surface();
        n.control = sf.size();
        n.picked = s->selection().parameters.size() / 2;
        n.net_line_indices = sf.n_u * polygon_indices(sf.n_v) + sf.n_v * polygon_indices(sf.n_u);
    }
    n.markers = markers(obj).size();
    return n;
}

double tolerance(const DataObject& obj) {
    BoundingBox b = obj.bounding_box();
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (b.max[size_t(k)] - b.min[size_t(k)]) * (b.max[size_t(k)] - b.min[size_t(k)]);
    double d = std::sqrt(d2);
    return d > 0 && std::isfinite(d) ? kRelativeTolerance * d : 1e-6;
}

Drawing make(const DataObject& obj) {
    Drawing g;
    g.counts = counts(obj);
    const Counts& n = g.counts;
    const double tol = tolerance(obj);
    auto append_points = [&g](const double* p, size_t count) { g.points.insert(g.points.end(), p, p + 3 * count); };
    if (auto* c = as_bspline_curve(&obj)) {
        const BSplineCurve& cv = c->curve();
        append_points(cv.points.data(), n.control);
        append_polygon(g.lines, 0, n.control, 1);
        std::vector<double> mk = marker_points(obj), pk = picked_points(obj);
        append_points(mk.data(), n.markers);
        append_points(pk.data(), n.picked);
        std::vector<double> t = curve_parameters(cv, tol), samples(3 * t.size());
        evaluate(cv, t, samples.data());
        const uint32_t first = uint32_t(g.points.size() / 3);
        append_points(samples.data(), t.size());
        append_polygon(g.lines, first, t.size(), 1);
        g.normals.assign(g.points.size(), 0.0);
        return g;
    }
    const BSplineSurface& sf = as_bspline_surface(&obj)->surface();
    append_points(sf.points.data(), n.control);
    for (size_t i = 0; i < sf.n_u; ++i) append_polygon(g.lines, uint32_t(i * sf.n_v), sf.n_v, 1);
    for (size_t j = 0; j < sf.n_v; ++j) append_polygon(g.lines, uint32_t(j), sf.n_u, uint32_t(sf.n_v));
    std::vector<double> mk = marker_points(obj), pk = picked_points(obj);
    append_points(mk.data(), n.markers);
    append_points(pk.data(), n.picked);
    g.normals.assign(g.points.size(), 0.0);
    MeshArrays m = tessellate(sf, tol);
    const uint32_t first = uint32_t(g.points.size() / 3);
    const size_t nv = m.points.size() / 3;
    append_points(m.points.data(), nv);
    g.normals.insert(g.normals.end(), m.vertex_normals.begin(), m.vertex_normals.end());
    g.normals.resize(g.points.size(), 0.0);
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    for (size_t f = 0; f + 1 < m.face_offsets.size(); ++f) {
        const uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
        for (uint32_t k = b; k < e; ++k) {
            uint32_t a = m.face_indices[k], c = m.face_indices[k + 1 < e ? k + 1 : b];
            edges.emplace_back(std::min(a, c), std::max(a, c));
            if (e - b == 3) g.triangles.push_back(first + a);
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (auto [a, c] : edges) g.lines.push_back(first + a), g.lines.push_back(first + c);
    return g;
}

}  // namespace of::bspline_draw

#include "bspline_selector.h"

#include <algorithm>
#include <cmath>

#include "bspline_drawing.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"
#include "openflipper/types/bspline_objects.h"
#include "openflipper/types/bspline_tessellate.h"

namespace of::sel {

namespace {

// Points on the spline with their parameters (1 per point for curves, 2 for surfaces).
struct Samples {
    int dims = 1;
    std::vector<double> params, points;
    size_t size() const { return points.size() / 3; }
};

Samples samples_of(const DataObject& obj) {
    Samples s;
    const double tol = bspline_draw::tolerance(obj);
    if (auto* c = as_bspline_curve(&obj)) {
        s.params = curve_parameters(c->curve(), tol);
        s.points.resize(3 * s.params.size());
        evaluate(c->curve(), s.params, s.points.data());
        return s;
    }
    const BSplineSurface& sf = as_bspline_surface(&obj)->surface();
    auto [u, v] = surface_parameters(sf, tol);
    s.dims = 2;
    s.points.resize(3 * u.size() * v.size());
    evaluate_grid(sf, u, v, s.points.data());
    for (double a : u)
        for (double b : v) s.params.push_back(a), s.params.push_back(b);
    return s;
}

// The point at parameter p (dims values).
Vec3 point_at(const DataObject& obj, const double* p) {
    Vec3 out{};
    if (auto* c = as_bspline_curve(&obj)) {
        evaluate(c->curve(), std::span<const double>(p, 1), out.data());
    } else {
        evaluate(as_bspline_surface(&obj)->surface(), std::span<const double>(p, 1), std::span<const double>(p + 1, 1), out.data());
    }
    return out;
}

std::pair<double, double> domain(const DataObject& obj, int d) {
    if (auto* c = as_bspline_curve(&obj)) return c->curve().domain();
    const BSplineSurface& s = as_bspline_surface(&obj)->surface();
    return d == 0 ? s.domain_u() : s.domain_v();
}

double ray_distance2(const Ray& r, const Vec3& p) {
    double q[3], dd = 0, qd = 0, qq = 0;
    for (int k = 0; k < 3; ++k) {
        q[k] = p[size_t(k)] - r.origin[size_t(k)];
        dd += r.direction[size_t(k)] * r.direction[size_t(k)];
        qd += q[k] * r.direction[size_t(k)];
        qq += q[k] * q[k];
    }
    return dd > 0 ? std::max(0.0, qq - qd * qd / dd) : qq;
}

double ray_parameter(const Ray& r, const Vec3& p) {
    double dd = 0, qd = 0;
    for (size_t k = 0; k < 3; ++k) dd += r.direction[k] * r.direction[k], qd += (p[k] - r.origin[k]) * r.direction[k];
    return dd > 0 ? qd / dd : 0;
}

// Refines parameter p (dims values, inside the domain) to a local minimum of
// the distance of its point to the ray: a pattern search from `step`, halving.
void refine_to_ray(const DataObject& obj, const Ray& ray, int dims, double* p, const double* step) {
    double h[2] = {step[0], dims > 1 ? step[1] : 0};
    double best = ray_distance2(ray, point_at(obj, p));
    for (int it = 0; it < 200 && (h[0] > 1e-15 || h[1] > 1e-15); ++it) {
        bool moved = false;
        for (int d = 0; d < dims; ++d) {
            auto [lo, hi] = domain(obj, d);
            for (double sign : {-1.0, 1.0}) {
                double q[2] = {p[0], dims > 1 ? p[1] : 0};
                q[d] = std::clamp(q[d] + sign * h[d], lo, hi);
                double dist = ray_distance2(ray, point_at(obj, q));
                if (dist < best) best = dist, p[d] = q[d], moved = true;
            }
        }
        if (!moved) h[0] *= 0.5, h[1] *= 0.5;
    }
}

struct Pick {
    std::vector<double> param;
    Vec3 point{};
    double t = 0;
};

// The parameter picked at window point (x, y), if a sample lies within the pick radius.
std::optional<Pick> pick_parameter(const DataObject& obj, const Samples& s, const ViewParams& view, double x, double y) {
    const size_t n = s.size();
    if (n == 0) return std::nullopt;
    Mat4 mvp = mul(view.projection, mul(view.view, world_transform(obj)));
    std::vector<double> xy(2 * n), w(n);
    project_points(xy.data(), w.data(), s.points.data(), n, 3, mvp, view.width, view.height);
    const double r2 = kBSplinePickRadiusPx * kBSplinePickRadiusPx;
    Ray ray = to_object(window_ray(view, x, y), world_transform(obj));
    int64_t best = -1;
    double bd = 1e300, bz = 1e300;
    for (size_t i = 0; i < n; ++i) {
        if (!(w[i] > 0)) continue;
        double dx = xy[2 * i] - x, dy = xy[2 * i + 1] - y, d = dx * dx + dy * dy;
        if (d > r2) continue;
        // Curves: nearest on screen (front-most on ties); surfaces: front-most near the ray.
        const double z = ray_parameter(ray, {s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]});
        bool better = s.dims == 1 ? (d < bd || (d == bd && z < bz)) : z < bz;
        if (better) best = int64_t(i), bd = d, bz = z;
    }
    if (best < 0) return std::nullopt;
    Pick p;
    p.param.assign(s.params.begin() + best * s.dims, s.params.begin() + (best + 1) * s.dims);
    double step[2] = {0, 0};
    for (int d = 0; d < s.dims; ++d) {
        auto [lo, hi] = domain(obj, d);
        step[d] = (hi - lo) / 64;
    }
    refine_to_ray(obj, ray, s.dims, p.param.data(), step);
    p.point = point_at(obj, p.param.data());
    p.t = ray_parameter(ray, p.point);
    return p;
}

// The nearest of count points (3 each) drawn within the pick radius of (x, y), front-most on ties.
int64_t nearest_drawn(const DataObject& obj, const double* pts, size_t count, const ViewParams& view, double x, double y) {
    Mat4 mvp = mul(view.projection, mul(view.view, world_transform(obj)));
    std::vector<double> xy(2 * count), w(count);
    project_points(xy.data(), w.data(), pts, count, 3, mvp, view.width, view.height);
    int64_t best = -1;
    double bd = kBSplinePickRadiusPx * kBSplinePickRadiusPx, bz = 1e300;
    for (size_t i = 0; i < count; ++i) {
        if (!(w[i] > 0)) continue;
        double dx = xy[2 * i] - x, dy = xy[2 * i + 1] - y, d = dx * dx + dy * dy;
        if (d > kBSplinePickRadiusPx * kBSplinePickRadiusPx) continue;
        if (d < bd || (d == bd && w[i] < bz)) best = int64_t(i), bd = d, bz = w[i];
    }
    return best;
}

std::vector<uint8_t> lasso(const DataObject& obj, const double* pts, size_t count, const SelectionRequest& r) {
    const ViewParams& v = *r.view;
    Mat4 mvp = mul(v.projection, mul(v.view, world_transform(obj)));
    std::vector<uint8_t> in(count);
    if (count) volume_lasso(in.data(), pts, count, 3, mvp, v.width, v.height, r.polygon.data(), r.polygon.size() / 2);
    return in;
}

double distance2(const double* a, const double* b, int dims) {
    double s = 0;
    for (int k = 0; k < dims; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
    return s;
}

class BSplineSelector final : public Selector {
public:
    explicit BSplineSelector(bool surface) : surface_(surface) {}

    std::vector<std::string> primitives() const override {
        if (surface_) return {"control_point", "knot_u", "knot_v", "point", "parameter"};
        return {"control_point", "knot", "point", "parameter"};
    }
    std::vector<std::string> metaphors(const std::string&) const override { return {"toggle", "sphere", "volume_lasso"}; }

    std::optional<ValueFunction> value_function(const std::string& primitive) const override {
        if (primitive == "point" || primitive == "parameter") return ValueFunction{"bspline", "select_parameters"};
        return std::nullopt;
    }

    std::span<uint8_t> mask(DataObject& obj, const std::string& primitive) const override {
        std::vector<uint8_t>* m = nullptr;
        if (auto* c = as_bspline_curve(&obj)) {
            if (primitive == "control_point") m = &c->selection().control_points;
            if (primitive == "knot") m = &c->selection().knots;
        } else if (auto* s = as_bspline_surface(&obj)) {
            if (primitive == "control_point") m = &s->selection().control_points;
            if (primitive == "knot_u") m = &s->selection().knots_u;
            if (primitive == "knot_v") m = &s->selection().knots_v;
        }
        if (!m) throw InvalidInput(obj.type_name() + " '" + primitive + "' selections are parameters (selection.parameters), not a mask");
        return {m->data(), m->size()};
    }

    std::optional<PickHit> pick(const DataObject& obj, const Ray&, const ViewParams& view, double x, double y) const override {
        auto p = pick_parameter(obj, samples_of(obj), view, x, y);
        if (!p) return std::nullopt;
        PickHit h;
        h.point = p->point;
        h.t = p->t;
        const std::vector<double>& cp = surface_ ? as_bspline_surface(&obj)->surface().points : as_bspline_curve(&obj)->curve().points;
        int64_t c = nearest_drawn(obj, cp.data(), cp.size() / 3, view, x, y);
        if (c >= 0) h.vertex = c, h.elements["control_point"] = c;
        return h;
    }

    std::vector<int64_t> select(DataObject& obj, const SelectionRequest& r) const override {
        const bool control = r.primitive == "control_point";
        std::vector<double> pts;
        std::vector<int64_t> index;  // element of each point
        if (control) {
            pts = surface_ ? as_bspline_surface(&obj)->surface().points : as_bspline_curve(&obj)->curve().points;
            for (size_t i = 0; i < pts.size() / 3; ++i) index.push_back(int64_t(i));
        } else {
            const int want = r.primitive == "knot_v" ? 1 : 0;
            std::vector<double> all = bspline_draw::marker_points(obj);
            std::vector<bspline_draw::Marker> ms = bspline_draw::markers(obj);
            for (size_t i = 0; i < ms.size(); ++i)
                if (ms[i].direction == want) {
                    pts.insert(pts.end(), all.begin() + 3 * std::ptrdiff_t(i), all.begin() + 3 * std::ptrdiff_t(i + 1));
                    index.push_back(ms[i].knot);
                }
        }
        std::vector<int64_t> out;
        const size_t n = index.size();
        if (r.metaphor == "volume_lasso") {
            std::vector<uint8_t> in = lasso(obj, pts.data(), n, r);
            for (size_t i = 0; i < n; ++i)
                if (in[i]) out.push_back(index[i]);
        } else {
            int64_t hit = nearest_drawn(obj, pts.data(), n, *r.view, (*r.point)[0], (*r.point)[1]);
            if (hit < 0) return out;
            if (r.metaphor == "toggle") return {index[size_t(hit)]};
            for (size_t i = 0; i < n; ++i)
                if (distance2(&pts[3 * i], &pts[3 * size_t(hit)], 3) <= *r.radius * *r.radius) out.push_back(index[i]);
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    NdArray select_values(DataObject& obj, const SelectionRequest& r) const override {
        Samples s = samples_of(obj);
        std::vector<double> chosen;
        if (r.metaphor == "volume_lasso") {
            std::vector<uint8_t> in = lasso(obj, s.points.data(), s.size(), r);
            for (size_t i = 0; i < s.size(); ++i)
                if (in[i]) chosen.insert(chosen.end(), s.params.begin() + std::ptrdiff_t(i) * s.dims, s.params.begin() + std::ptrdiff_t(i + 1) * s.dims);
        } else if (auto p = pick_parameter(obj, s, *r.view, (*r.point)[0], (*r.point)[1])) {
            chosen = p->param;
            if (r.metaphor == "sphere") {
                const double r2 = *r.radius * *r.radius;
                const bool embedding = r.primitive == "point";
                for (size_t i = 0; i < s.size(); ++i) {
                    double d = embedding ? distance2(&s.points[3 * i], p->point.data(), 3) : distance2(&s.params[i * size_t(s.dims)], p->param.data(), s.dims);
                    if (d <= r2) chosen.insert(chosen.end(), s.params.begin() + std::ptrdiff_t(i) * s.dims, s.params.begin() + std::ptrdiff_t(i + 1) * s.dims);
                }
            }
        }
        const int64_t rows = int64_t(chosen.size()) / s.dims;
        return s.dims == 1 ? NdArray::copy_of(chosen.data(), {rows}) : NdArray::copy_of(chosen.data(), {rows, 2});
    }

private:
    bool surface_;
};

}  // namespace

std::shared_ptr<const Selector> bspline_selector(bool surface) { return std::make_shared<BSplineSelector>(surface); }

}  // namespace of::sel

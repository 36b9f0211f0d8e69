#include "openflipper/selection/array_selector.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <type_traits>

#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"
#include "openflipper/selection/mesh_bvh.h"
#include "openflipper/selection/selectors.h"
#include "openflipper/selection/visibility.h"
#include "openflipper/types/array_object.h"

namespace of::sel {

namespace {

// One primitive type's elements on one object, validated.
struct Elements {
    const double* points = nullptr;
    size_t n_points = 0;
    size_t width = 0;             // point indices per element; 0: the elements are the points
    size_t count = 0;
    std::vector<uint32_t> rows;   // count * width point indices

    uint32_t corner(size_t i, size_t k) const { return width ? rows[i * width + k] : uint32_t(i); }
    size_t corners() const { return width ? width : 1; }
    Vec3 point(uint32_t p) const { return {points[3 * size_t(p)], points[3 * size_t(p) + 1], points[3 * size_t(p) + 2]}; }
    std::vector<double> representatives() const {
        if (!width) return {points, points + 3 * n_points};
        std::vector<double> out(3 * count, 0.0);
        for (size_t i = 0; i < count; ++i)
            for (size_t k = 0; k < width; ++k)
                for (size_t c = 0; c < 3; ++c) out[3 * i + c] += points[3 * size_t(rows[i * width + k]) + c] / double(width);
        return out;
    }
};

template <class T>
void read_rows(const ArrayObject& o, const std::string& name, Elements& e) {
    auto v = o.values<T>(name);
    e.rows.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        bool negative = false;
        if constexpr (std::is_signed_v<T>) negative = v[i] < 0;
        if (negative || uint64_t(v[i]) >= e.n_points)
            throw IndexOutOfRange(o.type_name() + " array '" + name + "' row " + std::to_string(i / e.width) + " refers to point " +
                                  std::to_string(int64_t(v[i])) + " of " + std::to_string(e.n_points));
        e.rows[i] = uint32_t(v[i]);
    }
}

Elements elements_of(const ArrayObject& o, const ArrayPrimitive& p) {
    const ArraySpec& ps = o.spec(p.positions);
    if (ps.dtype != DType::Float64 || ps.row_shape != std::vector<int64_t>{3})
        throw InvalidInput(o.type_name() + " " + p.name + " selection: positions '" + p.positions + "' must be float64 (n, 3)");
    Elements e;
    e.points = reinterpret_cast<const double*>(o.data(p.positions));
    e.n_points = o.rows(p.positions);
    e.count = e.n_points;
    if (p.elements.empty()) return e;
    const ArraySpec& es = o.spec(p.elements);
    if (es.row_shape.size() != 1 || es.row_shape[0] < 1)
        throw InvalidInput(o.type_name() + " " + p.name + " selection: '" + p.elements + "' must hold rows of point indices (m, k)");
    e.width = size_t(es.row_shape[0]);
    e.count = o.rows(p.elements);
    switch (es.dtype) {
        case DType::Int32: read_rows<int32_t>(o, p.elements, e); break;
        case DType::Int64: read_rows<int64_t>(o, p.elements, e); break;
        case DType::UInt32: read_rows<uint32_t>(o, p.elements, e); break;
        default:
            throw InvalidInput(o.type_name() + " " + p.name + " selection: '" + p.elements + "' must be int32, int64 or uint32, not " +
                               dtype_name(es.dtype));
    }
    return e;
}

// The element drawn nearest a window point.
struct Nearest {
    int64_t index = -1;
    double d2 = kArrayPickRadiusPx * kArrayPickRadiusPx;  // squared pixels
    double w = 1e300;                                       // clip w there (depth order on ties)
    Vec3 point{0, 0, 0};                                    // object space
};

struct Projected {
    std::vector<double> xy, w;
};

Projected project(const Elements& e, const Mat4& mvp, const ViewParams& v) {
    Projected p{std::vector<double>(2 * e.n_points), std::vector<double>(e.n_points)};
    project_points(p.xy.data(), p.w.data(), e.points, e.n_points, 3, mvp, v.width, v.height);
    return p;
}

// Squared distance from (x, y) to the segment a-b (window coordinates) and the parameter of its nearest point.
double segment_d2(const double* a, const double* b, double x, double y, double& s) {
    double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    s = l2 > 0 ? std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
    double ex = a[0] + s * dx - x, ey = a[1] + s * dy - y;
    return ex * ex + ey * ey;
}

// Barycentric coordinates of (x, y) in a window triangle; false outside (or degenerate).
bool inside_triangle(const double* a, const double* b, const double* c, double x, double y, double bary[3]) {
    double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (det == 0) return false;
    bary[1] = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / det;
    bary[2] = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
    bary[0] = 1 - bary[1] - bary[2];
    return bary[0] >= 0 && bary[1] >= 0 && bary[2] >= 0;
}

void consider(Nearest& best, int64_t i, double d2, double w, const Vec3& p) {
    if (d2 < best.d2 || (d2 == best.d2 && w < best.w)) best = {i, d2, w, p};
}

Vec3 lerp(const Vec3& a, const Vec3& b, double s) { return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])}; }

Nearest nearest(const Elements& e, const Projected& p, double x, double y) {
    Nearest best;
    auto xy = [&](uint32_t q) { return &p.xy[2 * size_t(q)]; };
    for (size_t i = 0; i < e.count; ++i) {
        const size_t k = e.corners();
        bool in_front = true;
        for (size_t c = 0; c < k; ++c) in_front = in_front && p.w[e.corner(i, c)] > 0;
        if (!in_front) continue;
        if (k == 1) {
            uint32_t q = e.corner(i, 0);
            double dx = xy(q)[0] - x, dy = xy(q)[1] - y;
            consider(best, int64_t(i), dx * dx + dy * dy, p.w[q], e.point(q));
            continue;
        }
        if (k >= 3) {  // inside the projected polygon (as a fan): distance 0
            uint32_t a = e.corner(i, 0);
            double bary[3];
            for (size_t c = 1; c + 1 < k; ++c) {
                uint32_t b = e.corner(i, c), d = e.corner(i, c + 1);
                if (!inside_triangle(xy(a), xy(b), xy(d), x, y, bary)) continue;
                // Window barycentrics made perspective-correct (divided by clip w): the point on the triangle itself.
                const double pw[3] = {bary[0] / p.w[a], bary[1] / p.w[b], bary[2] / p.w[d]}, sum = pw[0] + pw[1] + pw[2];
                Vec3 pa = e.point(a), pb = e.point(b), pd = e.point(d), q;
                for (int j = 0; j < 3; ++j) q[size_t(j)] = (pw[0] * pa[size_t(j)] + pw[1] * pb[size_t(j)] + pw[2] * pd[size_t(j)]) / sum;
                consider(best, int64_t(i), 0.0, 1.0 / sum, q);
                break;
            }
        }
        for (size_t c = 0; c < k; ++c) {  // the outline: a segment's line, a polygon's edges
            if (k == 2 && c == 1) break;
            uint32_t a = e.corner(i, c), b = e.corner(i, (c + 1) % k);
            double s;
            double d2 = segment_d2(xy(a), xy(b), x, y, s);
            consider(best, int64_t(i), d2, p.w[a] + s * (p.w[b] - p.w[a]), lerp(e.point(a), e.point(b), s));
        }
    }
    return best;
}

}  // namespace

DrawnHit nearest_drawn(const double* points, size_t n_points, const uint32_t* rows, size_t width, size_t count, const Mat4& mvp,
                       const ViewParams& view, double x, double y) {
    Elements e;
    e.points = points;
    e.n_points = n_points;
    e.width = width;
    e.count = width ? count : n_points;
    if (width) e.rows.assign(rows, rows + count * width);
    Nearest n = nearest(e, project(e, mvp, view), x, y);
    return {n.index, n.d2, n.w, n.point};
}

namespace {

double ray_parameter(const Ray& ray, const Vec3& p) {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    return dd > 0 ? ((p[0] - o[0]) * d[0] + (p[1] - o[1]) * d[1] + (p[2] - o[2]) * d[2]) / dd : 0;
}

std::vector<int64_t> set_indices(const std::vector<uint8_t>& in) {
    std::vector<int64_t> out;
    for (size_t i = 0; i < in.size(); ++i)
        if (in[i]) out.push_back(int64_t(i));
    return out;
}

class ArraySelector final : public Selector {
public:
    ArraySelector(std::vector<ArrayPrimitive> prims, std::string occluder) : prims_(std::move(prims)), occluder_(std::move(occluder)) {}

    std::vector<std::string> primitives() const override {
        std::vector<std::string> names;
        for (auto& p : prims_) names.push_back(p.name);
        return names;
    }
    std::vector<std::string> metaphors(const std::string&) const override {
        return {"toggle", "surface_lasso", "volume_lasso", "sphere"};
    }

    std::span<uint8_t> mask(DataObject& obj, const std::string& primitive) const override {
        ArrayObject& o = cast(obj);
        const ArrayPrimitive& p = find(primitive);
        const ArraySpec& ms = o.spec(p.mask);
        if ((ms.dtype != DType::Bool && ms.dtype != DType::UInt8) || !ms.row_shape.empty())
            throw InvalidInput(o.type_name() + " " + p.name + " selection: mask '" + p.mask + "' must be bool (n,)");
        size_t n = p.elements.empty() ? o.rows(p.positions) : o.rows(p.elements);
        if (o.rows(p.mask) != n) o.resize(p.mask, n);  // the primitives changed count: new elements start unselected
        return {reinterpret_cast<uint8_t*>(o.data(p.mask)), n};
    }

    std::optional<PickHit> pick(const DataObject& obj, const Ray& ray, const ViewParams& view, double x, double y) const override {
        const ArrayObject& o = cast(obj);
        Mat4 mvp = mul(view.projection, mul(view.view, world_transform(obj)));
        std::optional<PickHit> hit;
        Nearest overall;
        for (const ArrayPrimitive& p : prims_) {
            Elements e = elements_of(o, p);
            Nearest n = nearest(e, project(e, mvp, view), x, y);
            if (n.index < 0) continue;
            if (!hit) hit.emplace();
            hit->elements[p.name] = n.index;
            if (p.name == "vertex" || p.name == "point") hit->vertex = n.index;
            if (p.name == "edge") hit->edge = n.index;
            if (p.name == "face") hit->face = n.index;
            if (overall.index < 0 || n.d2 < overall.d2 || (n.d2 == overall.d2 && n.w < overall.w)) overall = n;
        }
        if (hit) {
            hit->point = overall.point;
            hit->t = ray_parameter(ray, overall.point);
            hit->barycentric = {1, 0, 0};
        }
        return hit;
    }

    std::vector<int64_t> select(DataObject& obj, const SelectionRequest& r) const override {
        const ArrayObject& o = cast(obj);
        const ArrayPrimitive& p = find(r.primitive);
        const ViewParams& view = *r.view;
        Elements e = elements_of(o, p);
        Mat4 mvp = mul(view.projection, mul(view.view, world_transform(obj)));
        if (r.metaphor == "toggle") {
            Nearest n = nearest(e, project(e, mvp, view), (*r.point)[0], (*r.point)[1]);
            return n.index < 0 ? std::vector<int64_t>{} : std::vector<int64_t>{n.index};
        }
        std::vector<double> reps = e.representatives();
        std::vector<uint8_t> in(e.count, 0);
        if (r.metaphor == "volume_lasso" || r.metaphor == "surface_lasso") {
            PolygonTester tester(r.polygon.data(), r.polygon.size() / 2);
            volume_lasso(in.data(), reps.data(), e.count, 3, mvp, view.width, view.height, tester);
            if (r.metaphor == "surface_lasso" && !occluder_.empty()) hide_occluded(o, in, reps, mvp, view);
            return set_indices(in);
        }
        if (r.metaphor == "sphere") {
            Ray ray = to_object(window_ray(view, (*r.point)[0], (*r.point)[1]), world_transform(obj));
            auto hit = pick(obj, ray, view, (*r.point)[0], (*r.point)[1]);
            if (!hit) return {};
            const double r2 = *r.radius * *r.radius;
            for (size_t i = 0; i < e.count; ++i) {
                double d2 = 0;
                for (size_t c = 0; c < 3; ++c) d2 += (reps[3 * i + c] - hit->point[c]) * (reps[3 * i + c] - hit->point[c]);
                in[i] = d2 <= r2;
            }
            return set_indices(in);
        }
        throw InvalidInput(obj.type_name() + " selection has no metaphor '" + r.metaphor + "'");
    }

private:
    static ArrayObject& cast(DataObject& obj) { return const_cast<ArrayObject&>(cast(static_cast<const DataObject&>(obj))); }
    static const ArrayObject& cast(const DataObject& obj) {
        const ArrayObject* o = as_array_object(&obj);
        if (!o) throw InvalidInput("the array selector cannot select on a " + obj.type_name() + " (not an array object)");
        return *o;
    }
    const ArrayPrimitive& find(const std::string& name) const {
        for (auto& p : prims_)
            if (p.name == name) return p;
        throw InvalidInput("no primitive type '" + name + "'");
    }

    // Clears the candidates hidden behind the occluder's triangles.
    void hide_occluded(const ArrayObject& o, std::vector<uint8_t>& in, const std::vector<double>& reps, const Mat4& mvp,
                       const ViewParams& view) const {
        Elements tri = elements_of(o, find(occluder_));
        if (tri.width != 3)
            throw InvalidInput(o.type_name() + " selection: the occluder '" + occluder_ + "' must have rows of 3 point indices");
        if (tri.count == 0) return;
        TriangleBvh bvh(tri.points, tri.n_points, tri.rows.data(), tri.count);
        BoundingBox box = o.bounding_box();
        double diag = 0;
        for (size_t k = 0; k < 3; ++k) diag += (box.max[k] - box.min[k]) * (box.max[k] - box.min[k]);
        const VisibilityMesh mesh{tri.points, tri.n_points, tri.rows.data(), tri.count, &bvh};
        filter_visible(in.data(), reps.data(), in.size(), 3, mvp, view.width, view.height, mesh, kVisibilityEpsilon * std::sqrt(diag));
    }

    std::vector<ArrayPrimitive> prims_;
    std::string occluder_;
};

}  // namespace

std::shared_ptr<const Selector> array_selector(std::vector<ArrayPrimitive> primitives, std::string occluder) {
    std::set<std::string> names;
    for (const ArrayPrimitive& p : primitives) {
        if (p.name.empty() || p.positions.empty() || p.mask.empty())
            throw InvalidInput("a selectable primitive needs a name, a positions array and a mask array");
        if (!names.insert(p.name).second) throw InvalidInput("primitive type '" + p.name + "' is declared twice");
    }
    if (!occluder.empty() && !names.count(occluder))
        throw InvalidInput("the occluder '" + occluder + "' is not one of the primitive types");
    return std::make_shared<ArraySelector>(std::move(primitives), std::move(occluder));
}

}  // namespace of::sel

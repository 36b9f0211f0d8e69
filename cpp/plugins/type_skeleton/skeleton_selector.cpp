#include "skeleton_selector.h"

#include <algorithm>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"
#include "skeleton_shape.h"

namespace of {

namespace {

using namespace skeleton_shape;
using sel::Mat4;
using sel::Ray;
using sel::ViewParams;

SkeletonObject& skeleton(DataObject& obj) {
    auto* s = as_skeleton(&obj);
    if (!s) throw InvalidInput("the skeleton selector cannot select on a " + obj.type_name());
    return *s;
}
const SkeletonObject& skeleton(const DataObject& obj) { return skeleton(const_cast<DataObject&>(obj)); }

Vec3 midpoint(const Segment& s) { return {0.5 * (s.a[0] + s.b[0]), 0.5 * (s.a[1] + s.b[1]), 0.5 * (s.a[2] + s.b[2])}; }
Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}; }
double dist2(const Vec3& a, const Vec3& b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
}

// Window coordinates and clip w of points.
struct Projected {
    std::vector<double> xy, w;
};
Projected project(const std::vector<Vec3>& p, const Mat4& mvp, const ViewParams& v) {
    Projected out{std::vector<double>(2 * p.size()), std::vector<double>(p.size())};
    sel::project_points(out.xy.data(), out.w.data(), p.empty() ? nullptr : p[0].data(), p.size(), 3, mvp, v.width, v.height);
    return out;
}

// The first parameter t >= 0 where ray o + t d enters the sphere, or NaN.
double ray_sphere(const Ray& ray, const Vec3& c, double r) {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    const Vec3 oc{o[0] - c[0], o[1] - c[1], o[2] - c[2]};
    const double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
    const double k = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - r * r;
    const double disc = b * b - a * k;
    if (!(a > 0) || disc < 0) return NAN;
    const double s = std::sqrt(disc);
    const double t0 = (-b - s) / a, t1 = (-b + s) / a;
    return t0 >= 0 ? t0 : t1 >= 0 ? 0.0 : NAN;  // inside the sphere: at the origin
}

double ray_parameter(const Ray& ray, const Vec3& p) {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    return dd > 0 ? ((p[0] - o[0]) * d[0] + (p[1] - o[1]) * d[1] + (p[2] - o[2]) * d[2]) / dd : 0;
}

struct Found {
    int64_t index = -1;
    Vec3 point{0, 0, 0};
    double t = 0;
};

// The joint toggle picks (see skeleton_selector.h).
Found pick_joint(const Shape& shape, const Ray& ray, const Projected& p, double x, double y) {
    Found best;
    for (size_t j = 0; j < shape.joints.size(); ++j) {
        const double t = ray_sphere(ray, shape.joints[j], shape.joint_radius);
        if (std::isnan(t) || (best.index >= 0 && t >= best.t)) continue;
        const Vec3& o = ray.origin;
        const Vec3& d = ray.direction;
        best = {int64_t(j), {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]}, t};
    }
    if (best.index >= 0) return best;
    double best_d2 = kSkeletonPickRadiusPx * kSkeletonPickRadiusPx, best_w = INFINITY;
    for (size_t j = 0; j < shape.joints.size(); ++j) {
        if (!(p.w[j] > 0)) continue;
        const double dx = p.xy[2 * j] - x, dy = p.xy[2 * j + 1] - y, d2 = dx * dx + dy * dy;
        if (d2 < best_d2 || (d2 == best_d2 && p.w[j] < best_w)) {
            best_d2 = d2, best_w = p.w[j];
            best = {int64_t(j), shape.joints[j], ray_parameter(ray, shape.joints[j])};
        }
    }
    return best;
}

// The bone toggle picks: segments are projected at their ends (bones first in shape.segments).
Found pick_bone(const Shape& shape, const SkeletonObject& s, const Ray& ray, const Projected& p, double x, double y) {
    Found best;
    double best_d2 = kSkeletonPickRadiusPx * kSkeletonPickRadiusPx, best_w = INFINITY;
    for (size_t b = 0; b < s.n_bones(); ++b) {
        const auto j = size_t(s.bone_joints()[b]), pj = size_t(s.parent(j));
        if (!(p.w[j] > 0 && p.w[pj] > 0)) continue;
        const double ax = p.xy[2 * pj], ay = p.xy[2 * pj + 1], dx = p.xy[2 * j] - ax, dy = p.xy[2 * j + 1] - ay;
        const double l2 = dx * dx + dy * dy;
        const double u = l2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / l2, 0.0, 1.0) : 0.0;
        const double ex = ax + u * dx - x, ey = ay + u * dy - y, d2 = ex * ex + ey * ey;
        const double w = p.w[pj] + u * (p.w[j] - p.w[pj]);
        if (d2 < best_d2 || (d2 == best_d2 && w < best_w)) {
            best_d2 = d2, best_w = w;
            // The point of the bone under the click: perspective-correct along the segment.
            const double v = u * p.w[pj] / (u * p.w[pj] + (1 - u) * p.w[j]);
            const Vec3 q = lerp(shape.segments[b].a, shape.segments[b].b, std::isfinite(v) ? v : u);
            best = {int64_t(b), q, ray_parameter(ray, q)};
        }
    }
    return best;
}

class SkeletonSelector final : public sel::Selector {
public:
    std::vector<std::string> primitives() const override { return {"joint", "subtree", "bone"}; }
    std::vector<std::string> metaphors(const std::string&) const override { return {"toggle", "volume_lasso", "sphere"}; }

    std::span<uint8_t> mask(DataObject& obj, const std::string& primitive) const override {
        SkeletonObject& s = skeleton(obj);
        const bool joints = primitive == "joint" || primitive == "subtree";
        if (!joints && primitive != "bone")
            throw InvalidInput("Skeleton has no primitive type '" + primitive + "' (has: joint, subtree, bone)");
        std::vector<uint8_t>& m = joints ? s.joint_selection : s.bone_selection;
        m.resize(joints ? s.n_joints() : s.n_bones(), 0);
        return {m.data(), m.size()};
    }

    std::optional<sel::PickHit> pick(const DataObject& obj, const Ray& ray, const ViewParams& view, double x, double y) const override {
        const SkeletonObject& s = skeleton(obj);
        const Shape shape = shape_of(s);
        const Projected p = project(shape.joints, mvp(obj, view), view);
        const Found joint = pick_joint(shape, ray, p, x, y);
        const Found bone = pick_bone(shape, s, ray, p, x, y);
        if (joint.index < 0 && bone.index < 0) return std::nullopt;
        sel::PickHit hit;
        const Found& first = joint.index >= 0 && (bone.index < 0 || joint.t <= bone.t) ? joint : bone;
        hit.point = first.point;
        hit.t = first.t;
        if (joint.index >= 0) hit.vertex = hit.elements["joint"] = joint.index;
        if (bone.index >= 0) hit.elements["bone"] = bone.index;
        return hit;
    }

    std::vector<int64_t> select(DataObject& obj, const sel::SelectionRequest& r) const override {
        const SkeletonObject& s = skeleton(obj);
        std::vector<uint8_t> in = chosen(obj, s, r);
        if (r.primitive == "subtree")  // parents come first: one pass adds the descendants
            for (size_t k = 0; k < s.n_joints(); ++k) in[k] = in[k] || (s.parent(k) >= 0 && in[size_t(s.parent(k))]);
        return indices(in);
    }

private:
    // The joints (primitive joint or subtree) or bones the metaphor itself chooses, as a mask.
    std::vector<uint8_t> chosen(const DataObject& obj, const SkeletonObject& s, const sel::SelectionRequest& r) const {
        const ViewParams& view = *r.view;
        const Shape shape = shape_of(s);
        const bool joints = r.primitive != "bone";
        const Mat4 m = mvp(obj, view);
        std::vector<uint8_t> in(joints ? s.n_joints() : s.n_bones(), 0);
        if (r.metaphor == "toggle") {
            const Ray ray = sel::to_object(sel::window_ray(view, (*r.point)[0], (*r.point)[1]), world_transform(obj));
            const Projected p = project(shape.joints, m, view);
            const double x = (*r.point)[0], y = (*r.point)[1];
            const Found f = joints ? pick_joint(shape, ray, p, x, y) : pick_bone(shape, s, ray, p, x, y);
            if (f.index >= 0) in[size_t(f.index)] = 1;
            return in;
        }
        std::vector<Vec3> reps = joints ? shape.joints : std::vector<Vec3>{};
        for (size_t b = 0; !joints && b < s.n_bones(); ++b) reps.push_back(midpoint(shape.segments[b]));
        if (r.metaphor == "volume_lasso") {
            sel::PolygonTester tester(r.polygon.data(), r.polygon.size() / 2);
            sel::volume_lasso(in.data(), reps.empty() ? nullptr : reps[0].data(), reps.size(), 3, m, view.width, view.height, tester);
            return in;
        }
        if (r.metaphor == "sphere") {
            const Ray ray = sel::to_object(sel::window_ray(view, (*r.point)[0], (*r.point)[1]), world_transform(obj));
            auto hit = pick(obj, ray, view, (*r.point)[0], (*r.point)[1]);
            if (!hit) return in;
            for (size_t i = 0; i < reps.size(); ++i) in[i] = dist2(reps[i], hit->point) <= *r.radius * *r.radius;
            return in;
        }
        throw InvalidInput("Skeleton " + r.primitive + " selection has no metaphor '" + r.metaphor + "'");
    }

    static Mat4 mvp(const DataObject& obj, const ViewParams& v) { return sel::mul(v.projection, sel::mul(v.view, world_transform(obj))); }
    static std::vector<int64_t> indices(const std::vector<uint8_t>& in) {
        std::vector<int64_t> out;
        for (size_t i = 0; i < in.size(); ++i)
            if (in[i]) out.push_back(int64_t(i));
        return out;
    }
};

}  // namespace

std::shared_ptr<const sel::Selector> skeleton_selector() { return std::make_shared<SkeletonSelector>(); }

}  // namespace of

// The point-cloud selector: primitive "vertex" (a point cloud's points are
// its vertices, as every type names them); metaphors toggle (the point
// whose projection lies nearest the click, within kPickRadiusPx pixels,
// front-most on ties), sphere (points within the radius of the picked point)
// and volume_lasso.
#include <algorithm>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"
#include "openflipper/selection/selector.h"
#include "openflipper/selection/selectors.h"
#include "openflipper/types/point_cloud.h"

namespace of::sel {

namespace {

constexpr double kPickRadiusPx = 4.0;

class PointCloudSelector final : public Selector {
public:
    std::vector<std::string> primitives() const override { return {"vertex"}; }
    std::vector<std::string> metaphors(const std::string&) const override { return {"toggle", "sphere", "volume_lasso"}; }

    static PointCloudObject& cast(DataObject& o) { return static_cast<PointCloudObject&>(o); }

    std::span<uint8_t> mask(DataObject& obj, const std::string&) const override {
        auto& pc = cast(obj);
        pc.selection().resize(pc.size(), 0);
        return {pc.selection().data(), pc.selection().size()};
    }

    std::optional<PickHit> pick(const DataObject& obj, const Ray& ray, const ViewParams& view, double x,
                                double y) const override {
        const auto& pc = static_cast<const PointCloudObject&>(obj);
        size_t n = pc.size();
        if (n == 0) return std::nullopt;
        Mat4 mvp = mul(view.projection, mul(view.view, world_transform(obj)));
        std::vector<double> xy(2 * n), w(n);
        project_points(xy.data(), w.data(), pc.positions().data(), n, 3, mvp, view.width, view.height);
        int64_t best = -1;
        double bd = kPickRadiusPx * kPickRadiusPx, bz = 1e300;
        for (size_t i = 0; i < n; ++i) {
            if (!(w[i] > 0)) continue;
            double dx = xy[2 * i] - x, dy = xy[2 * i + 1] - y, d = dx * dx + dy * dy;
            if (d > kPickRadiusPx * kPickRadiusPx) continue;
            if (d < bd || (d == bd && w[i] < bz)) best = int64_t(i), bd = d, bz = w[i];
        }
        if (best < 0) return std::nullopt;
        PickHit h;
        h.vertex = best;
        const double* p = &pc.positions()[3 * size_t(best)];
        h.point = {p[0], p[1], p[2]};
        // Ray parameter of the point's projection onto the ray, for depth order across objects.
        const Vec3& o = ray.origin;
        const Vec3& d = ray.direction;
        double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        h.t = dd > 0 ? ((p[0] - o[0]) * d[0] + (p[1] - o[1]) * d[1] + (p[2] - o[2]) * d[2]) / dd : 0;
        h.barycentric = {1, 0, 0};
        return h;
    }

    std::vector<int64_t> select(DataObject& obj, const SelectionRequest& r) const override {
        auto& pc = cast(obj);
        size_t n = pc.size();
        const ViewParams& view = *r.view;
        std::vector<int64_t> out;
        if (r.metaphor == "volume_lasso") {
            Mat4 mvp = mul(view.projection, mul(view.view, world_transform(obj)));
            std::vector<uint8_t> in(n);
            volume_lasso(in.data(), pc.positions().data(), n, 3, mvp, view.width, view.height, r.polygon.data(),
                         r.polygon.size() / 2);
            for (size_t i = 0; i < n; ++i)
                if (in[i]) out.push_back(int64_t(i));
            return out;
        }
        Ray ray = to_object(window_ray(view, (*r.point)[0], (*r.point)[1]), world_transform(obj));
        auto hit = pick(obj, ray, view, (*r.point)[0], (*r.point)[1]);
        if (!hit) return out;
        if (r.metaphor == "toggle") return {hit->vertex};
        double r2 = *r.radius * *r.radius;
        for (size_t i = 0; i < n; ++i) {
            const double* p = &pc.positions()[3 * i];
            double dx = p[0] - hit->point[0], dy = p[1] - hit->point[1], dz = p[2] - hit->point[2];
            if (dx * dx + dy * dy + dz * dz <= r2) out.push_back(int64_t(i));
        }
        return out;
    }

    UpdateType delete_selected(DataObject& obj, const std::string& primitive) const override {
        auto& pc = cast(obj);
        auto sel = mask(obj, primitive);
        std::vector<uint8_t> keep(sel.begin(), sel.end());
        size_t n = pc.size(), j = 0;
        for (size_t i = 0; i < n; ++i) {
            if (keep[i]) continue;
            for (int k = 0; k < 3; ++k) pc.positions()[3 * j + size_t(k)] = pc.positions()[3 * i + size_t(k)];
            if (pc.has_normals())
                for (int k = 0; k < 3; ++k) pc.normals()[3 * j + size_t(k)] = pc.normals()[3 * i + size_t(k)];
            if (pc.has_colors())
                for (int k = 0; k < 4; ++k) pc.colors()[4 * j + size_t(k)] = pc.colors()[4 * i + size_t(k)];
            if (pc.has_radii()) pc.radii()[j] = pc.radii()[i];
            pc.selection()[j] = 0;
            ++j;
        }
        if (j == n) return UpdateType::None;
        pc.resize(j);
        return UpdateType::Geometry | UpdateType::Topology | UpdateType::Selection | UpdateType::Color;
    }

    std::unique_ptr<DataObject> extract(const DataObject& obj, const std::string& primitive) const override {
        auto copy = obj.clone();
        auto& pc = static_cast<PointCloudObject&>(*copy);
        auto sel = mask(pc, primitive);
        for (auto& b : sel) b = !b;  // delete the complement
        delete_selected(pc, primitive);
        std::fill(pc.selection().begin(), pc.selection().end(), uint8_t(1));
        copy->set_name(obj.name() + " (selection)");
        return copy;
    }
};

}  // namespace

std::shared_ptr<const Selector> point_cloud_selector() { return std::make_shared<PointCloudSelector>(); }

}  // namespace of::sel

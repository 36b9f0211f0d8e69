#include "primitive_selector.h"

#include "openflipper/core/errors.h"
#include "openflipper/selection/array_selector.h"
#include "primitive_drawing.h"

namespace of {

namespace {

std::vector<uint32_t> rows_of(const NdArray& a) {
    std::vector<uint32_t> out;
    if (a.nbytes() == 0) return out;
    for (int64_t i : a.values<int64_t>()) out.push_back(uint32_t(i));
    return out;
}

class PrimitiveSelector final : public sel::Selector {
public:
    std::vector<std::string> primitives() const override { return {}; }
    std::vector<std::string> metaphors(const std::string&) const override { return {}; }

    std::optional<sel::PickHit> pick(const DataObject& obj, const sel::Ray& ray, const sel::ViewParams& view, double x,
                                     double y) const override {
        const DrawArrays d = primitive_draw_arrays(obj);
        const auto points = d.points.values<double>();
        const sel::Mat4 mvp = sel::mul(view.projection, sel::mul(view.view, obj.transform()));
        sel::DrawnHit best;
        for (const NdArray* rows : {&d.triangles, &d.lines}) {
            const std::vector<uint32_t> r = rows_of(*rows);
            if (r.empty()) continue;
            const size_t width = size_t(rows->shape[1]);
            sel::DrawnHit h = sel::nearest_drawn(points.data(), points.size() / 3, r.data(), width, r.size() / width, mvp, view, x, y);
            if (h.index >= 0 && (best.index < 0 || h.d2 < best.d2 || (h.d2 == best.d2 && h.w < best.w))) best = h;
        }
        if (best.index < 0) return std::nullopt;
        sel::PickHit hit;
        hit.point = best.point;
        const sel::Vec3& o = ray.origin;
        const sel::Vec3& dir = ray.direction;
        const double dd = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
        hit.t = dd > 0 ? ((best.point[0] - o[0]) * dir[0] + (best.point[1] - o[1]) * dir[1] + (best.point[2] - o[2]) * dir[2]) / dd : 0;
        return hit;
    }

    std::vector<int64_t> select(DataObject& obj, const sel::SelectionRequest&) const override { refuse(obj); }
    std::span<uint8_t> mask(DataObject& obj, const std::string&) const override { refuse(obj); }

private:
    [[noreturn]] static void refuse(const DataObject& obj) {
        throw InvalidInput(obj.type_name() + " objects are picked as a whole and have no elements to select");
    }
};

}  // namespace

std::shared_ptr<const sel::Selector> primitive_selector() { return std::make_shared<PrimitiveSelector>(); }

}  // namespace of

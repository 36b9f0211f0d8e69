#include "openflipper/selection/selector.h"

#include <algorithm>
#include <cmath>
#include <shared_mutex>

#include "openflipper/core/data_lock.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/type_registry.h"
#include "openflipper/selection/lasso.h"

namespace of::sel {

namespace {
std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}
void unsupported(const DataObject& obj, const std::string& what) {
    throw InvalidInput(obj.type_name() + " selection does not support " + what);
}
void announce(DataObject& obj, UpdateType t) {
    if (obj.scene()) obj.scene()->updated(obj.id(), t);
}
}  // namespace

Mode parse_mode(const std::string& s) {
    if (s == "select") return Mode::Select;
    if (s == "deselect") return Mode::Deselect;
    if (s == "toggle") return Mode::Toggle;
    throw InvalidInput("selection mode must be one of select, deselect, toggle; got '" + s + "'");
}

void Selector::grow(DataObject& obj, const std::string& p) const { unsupported(obj, "growing " + p + " selections"); }
void Selector::shrink(DataObject& obj, const std::string& p) const { unsupported(obj, "shrinking " + p + " selections"); }
void Selector::convert(DataObject& obj, const std::string& f, const std::string& t) const {
    unsupported(obj, "converting " + f + " to " + t + " selections");
}
UpdateType Selector::delete_selected(DataObject& obj, const std::string& p) const {
    unsupported(obj, "deleting selected " + p + "s");
    return UpdateType::None;
}
std::unique_ptr<DataObject> Selector::extract(const DataObject& obj, const std::string& p) const {
    unsupported(obj, "new objects from " + p + " selections");
    return nullptr;
}

NdArray Selector::select_values(DataObject& obj, const SelectionRequest& r) const {
    unsupported(obj, "values of " + r.primitive + " selections");
    return {};
}

SelectorRegistry& SelectorRegistry::instance() {
    static SelectorRegistry r;  // stateless: the slots live in the TypeRegistry
    return r;
}
void SelectorRegistry::add(const std::string& type_name, std::shared_ptr<const Selector> s) {
    TypeRegistry::instance().set_selector(type_name, std::move(s));
}
void SelectorRegistry::remove(const std::string& type_name) {
    if (TypeRegistry::instance().has(type_name)) TypeRegistry::instance().set_selector(type_name, nullptr);
}
bool SelectorRegistry::has(const std::string& type_name) const {
    auto& table = TypeRegistry::instance();
    return table.has(type_name) && table.get(type_name).hooks.selector != nullptr;
}
std::shared_ptr<const Selector> SelectorRegistry::get(const std::string& type_name) const {
    auto& table = TypeRegistry::instance();
    std::shared_ptr<const Selector> s;
    if (table.has(type_name)) s = table.get(type_name).hooks.selector;
    if (!s) {
        std::vector<std::string> known = this->types();
        throw InvalidInput("no selector for objects of type " + type_name + " (selectable types: " +
                           (known.empty() ? "none; are the type plug-ins loaded?" : join(known)) + ")");
    }
    return s;
}
std::vector<std::string> SelectorRegistry::types() const {
    std::vector<std::string> t;
    for (auto& name : TypeRegistry::instance().names())
        if (has(name)) t.push_back(name);
    return t;
}

void check_primitive(const Selector& s, const DataObject& obj, const std::string& primitive) {
    auto prims = s.primitives();
    if (std::find(prims.begin(), prims.end(), primitive) == prims.end())
        throw InvalidInput(obj.type_name() + " has no primitive type '" + primitive + "' (has: " + join(prims) + ")");
}

namespace {
// The selector of obj's type, once the request is valid for it.
std::shared_ptr<const Selector> checked_selector(DataObject& obj, const SelectionRequest& r) {
    auto s = SelectorRegistry::instance().get(obj.type_name());
    check_primitive(*s, obj, r.primitive);
    auto ms = s->metaphors(r.primitive);
    if (std::find(ms.begin(), ms.end(), r.metaphor) == ms.end())
        throw InvalidInput(obj.type_name() + " " + r.primitive + " selection has no metaphor '" + r.metaphor +
                           "' (has: " + join(ms) + ")");
    if (!r.view) throw InvalidInput("metaphor '" + r.metaphor + "' needs a view");
    check_view(*r.view);
    bool lasso = r.metaphor == "surface_lasso" || r.metaphor == "volume_lasso";
    if (lasso) {
        if (r.polygon.size() % 2) throw InvalidInput("lasso polygon must be a list of (x, y) pairs");
        check_polygon(r.polygon.data(), r.polygon.size() / 2);
    } else if (!r.point) {
        throw InvalidInput("metaphor '" + r.metaphor + "' needs point=(x, y)");
    } else {
        check_window_point((*r.point)[0], (*r.point)[1]);
    }
    if (r.metaphor == "sphere" && (!r.radius || !(*r.radius >= 0) || !std::isfinite(*r.radius)))
        throw InvalidInput("metaphor 'sphere' needs a finite radius >= 0");
    if (r.metaphor == "flood_fill" && r.max_angle && !(*r.max_angle >= 0 && *r.max_angle <= 180))
        throw InvalidInput("max_angle must be in [0, 180] degrees");
    return s;
}
}  // namespace

std::vector<int64_t> compute_selection(DataObject& obj, const SelectionRequest& r) {
    auto s = checked_selector(obj, r);
    const auto object_lock = data_lock(obj);
    std::shared_lock reading(*object_lock);  // a job may swap its result in meanwhile
    if (s->value_function(r.primitive))
        throw InvalidInput(obj.type_name() + " " + r.primitive + " selections are values, not indices (use compute_values)");
    return s->select(obj, r);
}

NdArray compute_values(DataObject& obj, const SelectionRequest& r) {
    auto s = checked_selector(obj, r);
    const auto object_lock = data_lock(obj);
    std::shared_lock reading(*object_lock);  // a job may swap its result in meanwhile
    if (!s->value_function(r.primitive))
        throw InvalidInput(obj.type_name() + " " + r.primitive + " selections are indices, not values");
    return s->select_values(obj, r);
}

size_t apply_selection(DataObject& obj, const std::string& primitive, std::span<const int64_t> indices, Mode mode) {
    auto s = SelectorRegistry::instance().get(obj.type_name());
    check_primitive(*s, obj, primitive);
    auto m = s->mask(obj, primitive);
    int64_t n = int64_t(m.size());
    for (int64_t i : indices)
        if (i < 0 || i >= n)
            throw IndexOutOfRange(primitive + " index " + std::to_string(i) + " out of range: " + obj.type_name() +
                                  " has " + std::to_string(n) + " " + primitive + "s (valid: 0.." +
                                  std::to_string(n - 1) + ")");
    for (int64_t i : indices) {
        uint8_t& b = m[size_t(i)];
        b = mode == Mode::Select ? 1 : mode == Mode::Deselect ? 0 : uint8_t(!b);
    }
    announce(obj, UpdateType::Selection);
    return indices.size();
}

void set_all(DataObject& obj, const std::string& primitive, bool value) {
    auto s = SelectorRegistry::instance().get(obj.type_name());
    check_primitive(*s, obj, primitive);
    auto m = s->mask(obj, primitive);
    std::fill(m.begin(), m.end(), uint8_t(value));
    announce(obj, UpdateType::Selection);
}

void invert(DataObject& obj, const std::string& primitive) {
    auto s = SelectorRegistry::instance().get(obj.type_name());
    check_primitive(*s, obj, primitive);
    for (auto& b : s->mask(obj, primitive)) b = !b;
    announce(obj, UpdateType::Selection);
}

std::optional<PickHit> pick_object(const DataObject& obj, const ViewParams& view, double x, double y) {
    check_view(view);
    auto s = SelectorRegistry::instance().get(obj.type_name());
    const Mat4 to_world = world_transform(obj);  // its groups' transforms and its own
    Ray ray = to_object(window_ray(view, x, y), to_world);
    const auto object_lock = data_lock(obj);
    std::shared_lock reading(*object_lock);  // a job may swap its result in meanwhile
    auto hit = s->pick(obj, ray, view, x, y);
    if (hit) {
        hit->object = obj.id();
        Vec3 local = hit->point;
        hit->point = transform_point(to_world, local);
    }
    return hit;
}

std::optional<PickHit> pick(const Scene& scene, const ViewParams& view, double x, double y) {
    check_view(view);
    auto& reg = SelectorRegistry::instance();
    std::optional<PickHit> best;
    for (ObjectId id : scene.ids()) {
        const DataObject& obj = scene.object(id);
        if (!scene.shown(id) || !reg.has(obj.type_name())) continue;
        auto hit = pick_object(obj, view, x, y);
        if (hit && (!best || hit->t < best->t)) best = hit;
    }
    return best;
}

}  // namespace of::sel

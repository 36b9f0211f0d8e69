#pragma once
// The selection base layer. It owns the metaphors and the modes and knows
// no data type: a type's selector (its TypeHooks::selector slot in the type
// table) says which primitive types it has, the metaphors each supports
// (standard or custom) and the operations. An input event goes base -> the
// selector of the object's type -> indices -> the object's mask, then
// Scene::updated(SELECTION).
//
// Standard metaphors: "toggle" (click), "surface_lasso" (visible only),
// "volume_lasso" (through), "sphere", "flood_fill", "boundary", "component".
// Modes: "select", "deselect", "toggle".
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "openflipper/core/array.h"
#include "openflipper/core/data_object.h"
#include "openflipper/selection/view_math.h"

namespace of {
class Scene;
}

namespace of::sel {

enum class Mode { Select, Deselect, Toggle };
Mode parse_mode(const std::string& s);  // throws InvalidInput

struct PickHit {
    ObjectId object = kNoObject;
    double t = 0;                       // ray parameter (0 near plane, 1 far plane)
    int64_t face = -1, vertex = -1, edge = -1, halfedge = -1;
    Vec3 point{0, 0, 0};                // world space
    Vec3 barycentric{0, 0, 0};          // in the hit triangle (PolyMesh: the fan triangle)
    std::map<std::string, int64_t> elements;  // by primitive name, for types beyond the fields above ("segment": 3)
};

struct SelectionRequest {
    std::string metaphor;
    std::string primitive;
    const ViewParams* view = nullptr;
    std::vector<double> polygon;        // x0, y0, x1, y1, ... window coordinates
    std::optional<std::array<double, 2>> point;
    std::optional<double> radius;       // sphere, object units
    std::optional<double> max_angle;    // flood fill, degrees
};

// Per-type selection work. Primitive names are singular and shared by every
// type ("vertex", "edge", "face", "cell"...; a point cloud's are "vertex"). Methods throw InvalidInput for unsupported primitives.
class Selector {
public:
    virtual ~Selector() = default;
    virtual std::vector<std::string> primitives() const = 0;
    virtual std::vector<std::string> metaphors(const std::string& primitive) const = 0;

    // Closest hit of an object-space ray (t as given by the ray) on obj, if any.
    virtual std::optional<PickHit> pick(const DataObject& obj, const Ray& object_ray, const ViewParams& view,
                                        double x, double y) const = 0;
    // The indices a metaphor chooses (sorted, unique); the base validated the request.
    virtual std::vector<int64_t> select(DataObject& obj, const SelectionRequest& r) const = 0;

    // The selection mask of a primitive (one byte per element, 0/1).
    virtual std::span<uint8_t> mask(DataObject& obj, const std::string& primitive) const = 0;

    // A primitive whose selection is a list of values the metaphors compute,
    // not a mask over existing elements (the parameters of points picked on
    // a curve): the registered function (plug-in, name) that applies them,
    // called with obj, values (what select_values returns) and mode; none
    // for mask primitives.
    struct ValueFunction {
        std::string plugin, function;
    };
    virtual std::optional<ValueFunction> value_function(const std::string&) const { return std::nullopt; }
    // The values a metaphor chooses for such a primitive (float64 rows); the base validated the request.
    virtual NdArray select_values(DataObject& obj, const SelectionRequest& r) const;

    // Operations; each changes masks (or data) and returns what changed.
    virtual void grow(DataObject& obj, const std::string& primitive) const;
    virtual void shrink(DataObject& obj, const std::string& primitive) const;
    virtual void convert(DataObject& obj, const std::string& from, const std::string& to) const;
    // Deletes the selected elements; returns the update to announce.
    virtual UpdateType delete_selected(DataObject& obj, const std::string& primitive) const;
    // A new object holding the selected part (not yet in a scene).
    virtual std::unique_ptr<DataObject> extract(const DataObject& obj, const std::string& primitive) const;
};

// The selector slots of the type table (TypeRegistry), seen by type name.
class SelectorRegistry {
public:
    static SelectorRegistry& instance();
    // Sets / clears a registered type's selector (InvalidInput naming the known types if it is not registered).
    void add(const std::string& type_name, std::shared_ptr<const Selector> s);
    void remove(const std::string& type_name);
    // The selector of obj's type; throws InvalidInput naming the type if none.
    std::shared_ptr<const Selector> get(const std::string& type_name) const;
    bool has(const std::string& type_name) const;
    std::vector<std::string> types() const;  // the types that have a selector
};

// Checks the primitive exists on obj's type (InvalidInput naming the choices).
void check_primitive(const Selector& s, const DataObject& obj, const std::string& primitive);

// Validates the request (metaphor supported for the primitive, view size,
// polygon, parameters) and returns the chosen indices. Changes nothing.
std::vector<int64_t> compute_selection(DataObject& obj, const SelectionRequest& r);
// The same for a value primitive (Selector::value_function): the values chosen.
NdArray compute_values(DataObject& obj, const SelectionRequest& r);

// Applies a mode to indices of obj's primitive mask. Checks every index
// first (IndexOutOfRange naming the bound), so a bad list changes nothing;
// announces UpdateType::Selection if obj is in a scene. Returns the count.
size_t apply_selection(DataObject& obj, const std::string& primitive, std::span<const int64_t> indices, Mode mode);
// Sets, clears or inverts a whole mask; announces the update.
void set_all(DataObject& obj, const std::string& primitive, bool value);
void invert(DataObject& obj, const std::string& primitive);

// The closest hit over the scene's visible objects that have a selector.
std::optional<PickHit> pick(const Scene& scene, const ViewParams& view, double x, double y);
// The hit on one object (its transform applied), or nothing.
std::optional<PickHit> pick_object(const DataObject& obj, const ViewParams& view, double x, double y);

}  // namespace of::sel

// lift: an example C++ plug-in (Algorithm interface): moves an object up by
// its transform and reports its bounding box. Built out of the tree by the
// CMakeLists.txt beside this file (its comment says how).
#include <array>

#include "openflipper/core/data_object.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/scene.h"

namespace {

using namespace of;

// A scene-changing function: the registry records the call (script log, replay) and backs the object up for undo.
Value lift(FunctionCall& c) {
    DataObject& obj = c.get_object("obj");
    std::array<double, 16> t = obj.transform();  // column-major: the translation is t[12..14]
    t[13] += c.get_double("dz");
    obj.set_transform(t);
    c.scene.updated(obj.id(), UpdateType::Transform);  // the renderer and the log follow
    return ObjectRef{obj.id()};
}

// A query: changes_scene = false, so nothing is recorded.
Value bbox_size(FunctionCall& c) {
    BoundingBox b = c.get_object("obj").bounding_box();
    return std::vector<double>{b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]};
}

void init(PluginContext& ctx) {
    ctx.info().description = "Example plug-in: lift an object, measure its bounding box";
    ctx.info().interfaces = {"Algorithm"};
    FunctionSpec up;
    up.name = "lift";
    up.doc = "Moves the object up (+y) by dz, through its transform. Returns the object.";
    up.params = {required_param("obj", ValueType::Object, "the object to move"),
                 param("dz", ValueType::Double, "how far, in world units", 0.5).range(-100, 100)};
    up.fn = lift;
    ctx.add_function(up);
    FunctionSpec size;
    size.name = "bbox_size";
    size.doc = "The object's bounding-box extent (x, y, z) in object units.";
    size.params = {required_param("obj", ValueType::Object, "any object")};
    size.changes_scene = false;
    size.fn = bbox_size;
    ctx.add_function(size);
}

}  // namespace

OF_PLUGIN(init)

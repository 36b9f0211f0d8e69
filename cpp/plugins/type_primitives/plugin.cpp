// type_primitives: registers the primitive object types Plane, Sphere,
// Light, Camera and Coordsys (cpp/types/primitive_objects.h), each with
// create, info and encode/decode derived from its field table
// (primitive_fields.h), drawn as arrays (primitive_drawing.h) by
// GeometryNode; the selector picks them as drawn
// (primitive_selector.h). Interfaces: Type, Selection. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/scenegraph/geometry_node.h"
#include "openflipper/scenegraph/node_factory.h"
#include "openflipper/types/primitive_fields.h"
#include "primitive_drawing.h"
#include "primitive_selector.h"

namespace {

std::vector<std::string> draw_modes(const std::string& type) {
    if (type == "Plane" || type == "Sphere") return {"smooth", "flat", "wireframe"};
    return {"wireframe"};  // a camera's frustum, a light's glyph, a frame's axes
}

void init(of::PluginContext& ctx) {
    ctx.info().description = "Primitive objects: plane, sphere, light, camera, coordinate system";
    ctx.info().interfaces = {"Type", "Selection"};
    for (const of::PrimitiveType& p : of::primitive_types()) {
        of::TypeInfo t;
        t.name = p.name;
        t.description = p.description;
        t.hooks.create = p.create;
        t.hooks.info = of::primitive_info;
        t.hooks.encode = of::encode_primitive;
        t.hooks.decode = of::decode_primitive;
        t.hooks.draw_modes = draw_modes(p.name);
        t.hooks.node = of::node_factory<of::GeometryNode>();
        t.hooks.gpu = of::array_gpu(of::primitive_draw_arrays);
        t.hooks.selector = of::primitive_selector();  // picked as a whole
        ctx.add_type(std::move(t));
    }
}

}  // namespace

OF_PLUGIN(init)

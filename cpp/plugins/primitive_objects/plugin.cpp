// primitive_objects: changes the parameters of the primitive objects
// (Plane, Sphere, Light, Camera, Coordsys) through the function registry,
// so each change is recorded and undoable: one function per type,
// set_<type>(obj, <field>=...), generated from the types' field table
// (types/primitive_fields.h). Fields left None keep their value. Setting
// a property in Python (light.intensity = 2) calls these.
// Interfaces: Algorithm. Batch: yes.
#include <cctype>

#include "openflipper/core/plugin_api.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/primitive_fields.h"

namespace {

using namespace of;

std::string lower(std::string s) {
    for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

FunctionSpec setter(const PrimitiveType& type) {
    FunctionSpec f;
    f.plugin = "primitive_objects";
    f.name = "set_" + lower(type.name);
    f.doc = "Sets parameters of a " + type.name + " (" + type.description + "); parameters left None keep their value. "
            "Validated together: on an error nothing changes. Returns the object. Undoable.";
    f.params.push_back(required_param("obj", ValueType::Object, "the " + type.name).of_type(type.name));
    for (const PrimitiveField& field : type.fields) f.params.push_back(param(field.name, field.type, field.doc));
    const std::string type_name = type.name;
    f.fn = [type_name](FunctionCall& c) -> Value {
        DataObject& o = c.get_object("obj");
        std::map<std::string, Value> values;
        for (const PrimitiveField& field : primitive_type(type_name)->fields)
            if (c.has(field.name)) values[field.name] = c.args.at(field.name);
        c.scene.backups().apply(o, "primitive_objects.set_" + lower(type_name), UpdateType::Geometry,
                                [&](DataObject& work) { set_primitive_fields(work, values); });
        return ObjectRef{o.id()};
    };
    return f;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Parameters of plane, sphere, light, camera and coordinate-system objects (recorded, undoable)";
    ctx.info().interfaces = {"Algorithm"};
    for (const PrimitiveType& type : primitive_types()) ctx.add_function(setter(type));
}

}  // namespace

OF_PLUGIN(init)

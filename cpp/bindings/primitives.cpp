// Bindings of the primitive objects (Plane, Sphere, Light, Camera,
// Coordsys): keyword constructors and properties generated from their
// field table (types/primitive_fields.h); setting a property validates
// (ValueError, nothing changed); on an object in a scene it is a call of
// the primitive_objects plug-in's set_<type> (recorded, undoable).
#include <cctype>

#include "openflipper/bindings/bindings.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/primitive_fields.h"
#include "openflipper/types/primitive_objects.h"

namespace of::py_bind {

namespace {

py::object field_value(const Value& v) {
    if (auto* d = std::get_if<std::vector<double>>(&v)) return py::make_tuple((*d)[0], (*d)[1], (*d)[2]);
    return from_value(v, nullptr);
}

// obj.<field> = value: in a scene through the registry (one recorded, undoable command).
void set_field(DataObject& o, const std::string& type, const std::string& field, const Value& value) {
    Scene* scene = alive(o).scene();
    if (!scene) return set_primitive_fields(o, {{field, value}});
    py::module_::import("openflipper").attr("plugins").attr("ensure_loaded")();
    std::string fn = "set_" + type;
    for (char& ch : fn) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    py::gil_scoped_release nogil;
    FunctionRegistry::instance().call(*scene, "primitive_objects", fn, {}, {{"obj", ObjectRef{o.id()}}, {field, value}});
}

template <class T>
py::class_<T, DataObject, std::shared_ptr<T>> bind_primitive(py::module_& m) {
    const PrimitiveType& type = *primitive_type(T::kTypeName);
    std::string doc = type.description + ". Keyword arguments (all optional): ";
    for (size_t i = 0; i < type.fields.size(); ++i) doc += (i ? ", " : "") + type.fields[i].name + " (" + type.fields[i].doc + ")";
    // The view camera is _core.Camera; the scene object binds as CameraObject (of.Camera).
    const std::string py_name = std::string(T::kTypeName) == "Camera" ? "CameraObject" : T::kTypeName;
    auto cls = py::class_<T, DataObject, std::shared_ptr<T>>(m, py_name.c_str(), (type.description + ".").c_str());
    cls.def(py::init([](py::kwargs kwargs) {
                auto obj = std::make_shared<T>();
                std::map<std::string, Value> values;
                for (auto [k, v] : kwargs) values[py::str(k)] = to_value(v);
                set_primitive_fields(*obj, values);
                return obj;
            }),
            doc.c_str());
    for (const PrimitiveField& f : type.fields) {
        std::string name = f.name;
        cls.def_property(
            name.c_str(), [name](T& o) { return field_value(primitive_type(T::kTypeName)->field(name).get(alive(o))); },
            [name](T& o, py::object v) { set_field(o, T::kTypeName, name, to_value(v)); },
            f.doc.c_str());
    }
    cls.def("info", [](T& o) { return from_value(primitive_info(alive(o)), nullptr); }, "The parameters as a dict.");
    return cls;
}

}  // namespace

void bind_primitives(py::module_& m) {
    bind_primitive<PlaneObject>(m);
    bind_primitive<SphereObject>(m);
    bind_primitive<LightObject>(m);
    bind_primitive<CameraObject>(m).def(
        "frustum_corners",
        [](CameraObject& o) {
            py::array_t<double> a({8, 3});
            auto c = alive(o).frustum_corners();
            for (size_t i = 0; i < 8; ++i)
                for (size_t k = 0; k < 3; ++k) a.mutable_at(py::ssize_t(i), py::ssize_t(k)) = c[i][k];
            return a;
        },
        "(8, 3): the near then the far rectangle (bottom-left, bottom-right, top-right, top-left), object space.");
    bind_primitive<CoordsysObject>(m);
}

}  // namespace of::py_bind

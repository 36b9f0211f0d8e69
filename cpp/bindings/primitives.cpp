// Bindings of the primitive objects (Plane, Sphere, Light, Camera,
// Coordsys): keyword constructors and properties generated from their
// field table (types/primitive_fields.h); setting a property validates
// (ValueError, nothing changed), logs the assignment and announces it.
#include "openflipper/bindings/bindings.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/primitive_fields.h"
#include "openflipper/types/primitive_objects.h"

namespace of::py_bind {

namespace {

py::object field_value(const Value& v) {
    if (auto* d = std::get_if<std::vector<double>>(&v)) return py::make_tuple((*d)[0], (*d)[1], (*d)[2]);
    return from_value(v, nullptr);
}

std::string literal(const Value& v) {
    if (auto* d = std::get_if<std::vector<double>>(&v)) {
        std::string s = "(";
        for (size_t i = 0; i < d->size(); ++i) s += (i ? ", " : "") + python_literal(Value((*d)[i]));
        return s + ")";
    }
    return python_literal(v);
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
            [name](T& o, py::object v) {
                Value value = to_value(v);
                set_primitive_fields(alive(o), {{name, value}});
                log_line(o, object_expr(o) + "." + name + " = " + literal(primitive_type(T::kTypeName)->field(name).get(o)));
                if (o.scene()) o.scene()->updated(o.id(), UpdateType::Geometry);
            },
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

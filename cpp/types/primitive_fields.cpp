#include "openflipper/types/primitive_fields.h"

#include <sstream>

#include "openflipper/core/errors.h"
#include "openflipper/types/primitive_objects.h"

namespace of {

namespace {

double as_number(const Value& v, const std::string& what) {
    if (auto* d = std::get_if<double>(&v)) return *d;
    if (auto* i = std::get_if<int64_t>(&v)) return double(*i);
    throw InvalidInput(what + " must be a number, got a " + value_type_name(type_of(v)));
}

Vec3 as_vec3(const Value& v, const std::string& what) {
    std::vector<double> x;
    if (auto* d = std::get_if<std::vector<double>>(&v)) x = *d;
    else if (auto* i = std::get_if<std::vector<int64_t>>(&v)) x.assign(i->begin(), i->end());
    else if (auto* a = std::get_if<NdArray>(&v); a && a->dtype == DType::Float64) x.assign(a->values<double>().begin(), a->values<double>().end());
    else throw InvalidInput(what + " must be 3 numbers (x, y, z), got a " + value_type_name(type_of(v)));
    if (x.size() != 3) throw InvalidInput(what + " must be 3 numbers (x, y, z), got " + std::to_string(x.size()));
    return {x[0], x[1], x[2]};
}

template <class T>
T& cast(DataObject& o) {
    return dynamic_cast<T&>(o);
}
template <class T>
const T& cast(const DataObject& o) {
    return dynamic_cast<const T&>(o);
}

template <class T>
PrimitiveField vec(const char* name, Vec3 T::*m, const char* doc) {
    std::string what = std::string(T::kTypeName) + "." + name;
    return {name, ValueType::DoubleList, doc, [m](const DataObject& o) -> Value {
                const Vec3& v = cast<T>(o).*m;
                return std::vector<double>(v.begin(), v.end());
            },
            [m, what](DataObject& o, const Value& v) { cast<T>(o).*m = as_vec3(v, what); }};
}

template <class T>
PrimitiveField num(const char* name, double T::*m, const char* doc) {
    std::string what = std::string(T::kTypeName) + "." + name;
    return {name, ValueType::Double, doc, [m](const DataObject& o) -> Value { return cast<T>(o).*m; },
            [m, what](DataObject& o, const Value& v) { cast<T>(o).*m = as_number(v, what); }};
}

template <class T>
PrimitiveField flag(const char* name, bool T::*m, const char* doc) {
    std::string what = std::string(T::kTypeName) + "." + name;
    return {name, ValueType::Bool, doc, [m](const DataObject& o) -> Value { return cast<T>(o).*m; },
            [m, what](DataObject& o, const Value& v) {
                auto* b = std::get_if<bool>(&v);
                if (!b) throw InvalidInput(what + " must be True or False");
                cast<T>(o).*m = *b;
            }};
}

template <class T>
PrimitiveType type(const char* description, std::vector<PrimitiveField> fields) {
    return {T::kTypeName, description, [] { return std::make_unique<T>(); },
            [](const DataObject& o) { cast<T>(o).validate(); }, std::move(fields)};
}

std::vector<PrimitiveType> make_types() {
    using L = LightObject;
    using C = CameraObject;
    PrimitiveField kind{"kind", ValueType::String, "point, directional or spot",
                        [](const DataObject& o) -> Value { return std::string(light_kind_name(cast<L>(o).kind)); },
                        [](DataObject& o, const Value& v) {
                            auto* s = std::get_if<std::string>(&v);
                            if (!s) throw InvalidInput("Light.kind must be a string (point, directional, spot)");
                            cast<L>(o).kind = parse_light_kind(*s);
                        }};
    return {
        type<PlaneObject>("a rectangle of a plane",
                          {vec("point", &PlaneObject::point, "a point on the plane (the rectangle's center)"),
                           vec("normal", &PlaneObject::normal, "normal direction (need not be unit length)"),
                           num("width", &PlaneObject::width, "extent along the first in-plane axis"),
                           num("height", &PlaneObject::height, "extent along the second in-plane axis")}),
        type<SphereObject>("a sphere", {vec("center", &SphereObject::center, "center"), num("radius", &SphereObject::radius, "radius (> 0)")}),
        type<L>("a point, directional or spot light",
                {kind, vec("position", &L::position, "where point and spot lights are"),
                 vec("direction", &L::direction, "where directional and spot lights shine"),
                 vec("color", &L::color, "RGB in 0..1"), num("intensity", &L::intensity, "brightness factor (>= 0)"),
                 num("spot_angle", &L::spot_angle, "spot cone half-angle in degrees (0, 90]"),
                 num("spot_exponent", &L::spot_exponent, "spot falloff exponent (>= 0)")}),
        type<C>("a camera, drawn as its frustum",
                {vec("position", &C::position, "eye"), vec("target", &C::target, "point looked at"), vec("up", &C::up, "up direction"),
                 num("fovy", &C::fovy, "vertical field of view in degrees"), num("aspect", &C::aspect, "width / height"),
                 num("near_plane", &C::near_plane, "near clip distance (> 0)"), num("far_plane", &C::far_plane, "far clip distance (> near)"),
                 flag("orthographic", &C::orthographic, "orthographic instead of perspective projection"),
                 num("ortho_height", &C::ortho_height, "orthographic view height")}),
        type<CoordsysObject>("a coordinate frame at the object's transform", {num("size", &CoordsysObject::size, "axis length (> 0)")}),
    };
}

std::string text_of(const Value& v) {
    if (auto* d = std::get_if<std::vector<double>>(&v)) {
        std::ostringstream s;
        s << "(" << (*d)[0] << ", " << (*d)[1] << ", " << (*d)[2] << ")";
        return s.str();
    }
    return python_literal(v);
}

}  // namespace

const PrimitiveField& PrimitiveType::field(const std::string& n) const {
    for (auto& f : fields)
        if (f.name == n) return f;
    std::string known;
    for (auto& f : fields) known += (known.empty() ? "" : ", ") + f.name;
    throw InvalidInput(name + " has no parameter '" + n + "' (has: " + known + ")");
}

const std::vector<PrimitiveType>& primitive_types() {
    static const std::vector<PrimitiveType> types = make_types();
    return types;
}

const PrimitiveType* primitive_type(const std::string& name) {
    for (auto& t : primitive_types())
        if (t.name == name) return &t;
    return nullptr;
}

void set_primitive_fields(DataObject& obj, const std::map<std::string, Value>& values) {
    const PrimitiveType* t = primitive_type(obj.type_name());
    if (!t) throw InvalidInput(obj.type_name() + " is not a primitive type");
    auto work = obj.clone();
    for (auto& [name, v] : values) t->field(name).set(*work, v);
    t->validate(*work);
    obj.assign_data(*work);
}

ValueDict primitive_info(const DataObject& obj) {
    const PrimitiveType* t = primitive_type(obj.type_name());
    if (!t) throw InvalidInput(obj.type_name() + " is not a primitive type");
    ValueDict d;
    for (auto& f : t->fields) {
        Value v = f.get(obj);
        if (auto* x = std::get_if<double>(&v)) d[f.name] = *x;
        else if (auto* b = std::get_if<bool>(&v)) d[f.name] = *b;
        else if (auto* s = std::get_if<std::string>(&v)) d[f.name] = *s;
        else d[f.name] = text_of(v);
    }
    return d;
}

EncodedObject encode_primitive(const DataObject& obj) {
    const PrimitiveType* t = primitive_type(obj.type_name());
    if (!t) throw InvalidInput(obj.type_name() + " is not a primitive type");
    EncodedObject e;
    e.type = t->name;
    for (auto& f : t->fields) {
        Value v = f.get(obj);
        if (auto* x = std::get_if<std::vector<double>>(&v)) e.arrays[f.name] = NdArray::copy_of(x->data(), {3});
        else if (auto* d = std::get_if<double>(&v)) e.attributes[f.name] = *d;
        else if (auto* b = std::get_if<bool>(&v)) e.attributes[f.name] = *b;
        else if (auto* s = std::get_if<std::string>(&v)) e.attributes[f.name] = *s;
    }
    return e;
}

std::unique_ptr<DataObject> decode_primitive(const EncodedObject& e) {
    const PrimitiveType* t = primitive_type(e.type);
    if (!t) throw InvalidInput(e.type + " is not a primitive type");
    auto obj = t->create();
    for (auto& f : t->fields) {
        if (f.type == ValueType::DoubleList) {
            auto it = e.arrays.find(f.name);
            if (it == e.arrays.end()) throw InvalidInput(e.type + ": the encoded object lacks the array '" + f.name + "'");
            f.set(*obj, it->second);
            continue;
        }
        auto it = e.attributes.find(f.name);
        if (it == e.attributes.end()) throw InvalidInput(e.type + ": the encoded object lacks the attribute '" + f.name + "'");
        Value v;
        std::visit([&](const auto& x) {
            using X = std::decay_t<decltype(x)>;
            if constexpr (!std::is_same_v<X, std::monostate>) v = x;
        }, it->second);
        f.set(*obj, v);
    }
    t->validate(*obj);
    return obj;
}

}  // namespace of

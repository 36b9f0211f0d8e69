#include "openflipper/core/object_properties.h"

#include <cmath>
#include <cstring>

#include "openflipper/core/errors.h"
#include "openflipper/core/memory_budget.h"
#include "openflipper/core/text.h"

namespace of {

namespace {

std::vector<double> numbers(const std::string& name, const Value& v) {
    if (auto* d = std::get_if<std::vector<double>>(&v)) return *d;
    if (auto* i = std::get_if<std::vector<int64_t>>(&v)) return {i->begin(), i->end()};
    if (auto* a = std::get_if<NdArray>(&v)) {
        std::vector<double> out;
        switch (a->dtype) {
            case DType::Float64: for (double x : a->values<double>()) out.push_back(x); break;
            case DType::Float32: for (float x : a->values<float>()) out.push_back(x); break;
            case DType::Int64: for (int64_t x : a->values<int64_t>()) out.push_back(double(x)); break;
            case DType::Int32: for (int32_t x : a->values<int32_t>()) out.push_back(x); break;
            case DType::UInt32: for (uint32_t x : a->values<uint32_t>()) out.push_back(x); break;
            case DType::UInt8: for (uint8_t x : a->values<uint8_t>()) out.push_back(x); break;
            case DType::Bool: throw InvalidInput(name + " must hold numbers, got a bool array");
        }
        return out;
    }
    throw InvalidInput(name + " must be a sequence of numbers, got " + value_type_name(type_of(v)));
}

bool need_bool(const std::string& name, const Value& v) {
    if (auto* b = std::get_if<bool>(&v)) return *b;
    throw InvalidInput(name + " must be True or False, got " + value_type_name(type_of(v)));
}

Value texture_value(const TextureImage& t) {
    std::vector<std::byte> bytes(t.rgba.size());
    std::memcpy(bytes.data(), t.rgba.data(), bytes.size());
    return NdArray::from_bytes(DType::UInt8, {t.height, t.width, 4}, std::move(bytes));
}

}  // namespace

const std::vector<std::string>& object_property_names() {
    static const std::vector<std::string> names = {"name", "visible", "target", "source", "base_color", "opacity", "line_color", "line_width",
                                                         "transform", "texture", "point_size", "depth_test", "backface_culling",
                                                         "show_bounding_box", "show_coordsys"};
    return names;
}

bool is_object_property(const std::string& name) {
    for (auto& n : object_property_names())
        if (n == name) return true;
    return false;
}

Value get_object_property(const DataObject& o, const std::string& name) {
    if (name == "name") return o.name();
    if (name == "visible") return o.visible();
    if (name == "target") return o.target();
    if (name == "source") return o.source();
    if (name == "base_color") {
        auto& c = o.appearance().base_color;
        if (!c) return std::monostate{};
        return std::vector<double>{(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
    }
    if (name == "opacity") return double(o.appearance().opacity);
    if (name == "line_color") {
        auto& c = o.appearance().line_color;
        if (!c) return std::monostate{};
        return std::vector<double>{(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
    }
    if (name == "line_width") return double(o.appearance().line_width);
    if (name == "transform") {
        double rows[16];
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) rows[r * 4 + c] = o.transform()[size_t(c * 4 + r)];
        return NdArray::copy_of(rows, {4, 4});
    }
    if (name == "texture") {
        auto& t = o.appearance().texture;
        return t ? texture_value(*t) : Value{};
    }
    if (name == "point_size") {
        auto& p = o.appearance().point_size;
        return p ? Value(double(*p)) : Value{};
    }
    if (name == "depth_test" || name == "backface_culling") {
        auto& b = name == "depth_test" ? o.appearance().depth_test : o.appearance().backface_culling;
        return b ? Value(*b) : Value{};
    }
    if (name == "show_bounding_box") return o.appearance().show_bounding_box;
    if (name == "show_coordsys") return o.appearance().show_coordsys;
    throw InvalidInput("objects have no property '" + to_utf8(name) + "'");
}

Value canonical_property(const std::string& name, const Value& v) {
    if (name == "name") {
        auto* s = std::get_if<std::string>(&v);
        if (!s) throw InvalidInput("name must be a str, got " + std::string(value_type_name(type_of(v))));
        if (!is_utf8(*s)) throw InvalidInput("name must be text (valid UTF-8), got " + python_str_literal(*s));
        return *s;
    }
    if (name == "visible" || name == "target" || name == "source") return need_bool(name, v);
    if (name == "base_color" || name == "line_color") {
        if (std::holds_alternative<std::monostate>(v)) return v;
        std::vector<double> c = numbers(name, v);
        if (c.size() != 3 && c.size() != 4) throw InvalidInput(name + " must be (r, g, b) or (r, g, b, a) in 0..1, or None");
        if (c.size() == 3) c.push_back(1.0);
        for (double& x : c) {
            if (!(x >= 0.0 && x <= 1.0)) throw InvalidInput(name + " components must lie in 0..1, got " + python_literal(Value(x)));
            x = double(float(x));  // stored as float: the value recorded is the value kept
        }
        return c;
    }
    if (name == "opacity") {
        double x;
        if (auto* d = std::get_if<double>(&v)) x = *d;
        else if (auto* i = std::get_if<int64_t>(&v)) x = double(*i);
        else throw InvalidInput("opacity must be a number in 0..1, got " + std::string(value_type_name(type_of(v))));
        if (!(x >= 0.0 && x <= 1.0)) throw InvalidInput("opacity must lie in 0..1, got " + python_literal(Value(x)));
        return double(float(x));  // stored as float: the value recorded is the value kept
    }
    if (name == "line_width") {
        double x;
        if (auto* d = std::get_if<double>(&v)) x = *d;
        else if (auto* i = std::get_if<int64_t>(&v)) x = double(*i);
        else throw InvalidInput("line_width must be a number of pixels in (0, 64], got " + std::string(value_type_name(type_of(v))));
        if (!(x > 0.0 && x <= 64.0)) throw InvalidInput("line_width must lie in (0, 64] pixels, got " + python_literal(Value(x)));
        return double(float(x));
    }
    if (name == "point_size") {
        if (std::holds_alternative<std::monostate>(v)) return v;
        double x;
        if (auto* d = std::get_if<double>(&v)) x = *d;
        else if (auto* i = std::get_if<int64_t>(&v)) x = double(*i);
        else throw InvalidInput("point_size must be a number of pixels in (0, 256] or None, got " + std::string(value_type_name(type_of(v))));
        if (!(x > 0.0 && x <= 256.0)) throw InvalidInput("point_size must lie in (0, 256] pixels, got " + python_literal(Value(x)));
        return double(float(x));
    }
    if (name == "depth_test" || name == "backface_culling") {
        if (std::holds_alternative<std::monostate>(v)) return v;
        if (auto* b = std::get_if<bool>(&v)) return *b;
        throw InvalidInput(name + " must be True, False or None (inherited), got " + value_type_name(type_of(v)));
    }
    if (name == "show_bounding_box" || name == "show_coordsys") return need_bool(name, v);
    if (name == "transform") {
        auto* a = std::get_if<NdArray>(&v);
        if (a && a->shape != std::vector<int64_t>{4, 4}) throw InvalidInput("transform must be a 4x4 matrix, got " + a->describe());
        std::vector<double> m = numbers(name, v);
        if (m.size() != 16) throw InvalidInput("transform must be a 4x4 matrix (16 numbers), got " + std::to_string(m.size()));
        for (double x : m)
            if (!std::isfinite(x)) throw InvalidInput("transform must be finite, got " + python_literal(Value(x)));
        return NdArray::copy_of(m.data(), {4, 4});
    }
    if (name == "texture") {
        if (std::holds_alternative<std::monostate>(v)) return v;
        auto* a = std::get_if<NdArray>(&v);
        if (!a || a->dtype != DType::UInt8 || a->shape.size() != 3 || (a->shape[2] != 3 && a->shape[2] != 4) || a->shape[0] < 1 ||
            a->shape[1] < 1)
            throw InvalidInput("texture must be an (H, W, 3) or (H, W, 4) uint8 image" +
                               (a ? ", got " + a->describe() : std::string(", got ") + value_type_name(type_of(v))));
        const size_t texels = size_t(a->shape[0]) * size_t(a->shape[1]);
        // RGBA copies: the canonical value, the object's image and the recorded command's.
        require_memory(3.0 * 4.0 * double(texels), "a " + std::to_string(a->shape[0]) + "x" + std::to_string(a->shape[1]) + " texture");
        if (a->shape[2] == 4) return *a;
        std::vector<std::byte> rgba(texels * 4, std::byte{255});
        for (size_t p = 0; p < texels; ++p)
            for (size_t k = 0; k < 3; ++k) rgba[p * 4 + k] = a->data()[p * 3 + k];
        return NdArray::from_bytes(DType::UInt8, {a->shape[0], a->shape[1], 4}, std::move(rgba));
    }
    throw InvalidInput("objects have no property '" + to_utf8(name) + "' (properties: name, visible, target, source, base_color, "
                       "opacity, line_color, line_width, transform, texture, point_size, depth_test, backface_culling, "
                       "show_bounding_box, show_coordsys)");
}

UpdateType set_object_property(DataObject& o, const std::string& name, const Value& v) {
    if (name == "name") {
        o.set_name(std::get<std::string>(v));
        return UpdateType::Name;
    }
    if (name == "visible") {
        o.set_visible(std::get<bool>(v));
        return UpdateType::Visibility;
    }
    if (name == "target" || name == "source") {
        if (name == "target") o.set_target(std::get<bool>(v));
        else o.set_source(std::get<bool>(v));
        return UpdateType::Flags;
    }
    if (name == "base_color") {
        Appearance look = o.appearance();
        if (auto* c = std::get_if<std::vector<double>>(&v)) look.base_color = std::array<float, 4>{float((*c)[0]), float((*c)[1]), float((*c)[2]), float((*c)[3])};
        else look.base_color.reset();
        o.set_appearance(std::move(look));
        return UpdateType::Color;
    }
    if (name == "opacity") {
        Appearance look = o.appearance();
        look.opacity = float(std::get<double>(v));
        o.set_appearance(std::move(look));
        return UpdateType::Color;
    }
    if (name == "line_color") {
        Appearance look = o.appearance();
        if (auto* c = std::get_if<std::vector<double>>(&v)) look.line_color = std::array<float, 4>{float((*c)[0]), float((*c)[1]), float((*c)[2]), float((*c)[3])};
        else look.line_color.reset();
        o.set_appearance(std::move(look));
        return UpdateType::Color;
    }
    if (name == "line_width") {
        Appearance look = o.appearance();
        look.line_width = float(std::get<double>(v));
        o.set_appearance(std::move(look));
        return UpdateType::Color;
    }
    if (name == "point_size" || name == "depth_test" || name == "backface_culling" || name == "show_bounding_box" ||
        name == "show_coordsys") {
        Appearance look = o.appearance();
        if (name == "point_size") look.point_size = std::holds_alternative<std::monostate>(v) ? std::nullopt : std::optional<float>(float(std::get<double>(v)));
        if (name == "depth_test") look.depth_test = std::holds_alternative<std::monostate>(v) ? std::nullopt : std::optional<bool>(std::get<bool>(v));
        if (name == "backface_culling") look.backface_culling = std::holds_alternative<std::monostate>(v) ? std::nullopt : std::optional<bool>(std::get<bool>(v));
        if (name == "show_bounding_box") look.show_bounding_box = std::get<bool>(v);
        if (name == "show_coordsys") look.show_coordsys = std::get<bool>(v);
        o.set_appearance(std::move(look));
        return UpdateType::Color;
    }
    if (name == "transform") {
        auto m = std::get<NdArray>(v).values<double>();
        std::array<double, 16> t;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) t[size_t(c * 4 + r)] = m[size_t(r * 4 + c)];
        o.set_transform(t);
        return UpdateType::Transform;
    }
    if (name == "texture") {
        Appearance look = o.appearance();
        if (auto* a = std::get_if<NdArray>(&v)) {
            auto tex = std::make_shared<TextureImage>();
            tex->height = int(a->shape[0]);
            tex->width = int(a->shape[1]);
            tex->rgba.resize(a->nbytes());
            std::memcpy(tex->rgba.data(), a->data(), a->nbytes());
            look.texture = std::move(tex);
        } else {
            look.texture.reset();
        }
        o.set_appearance(std::move(look));
        return UpdateType::Color;
    }
    throw InvalidInput("objects have no property '" + to_utf8(name) + "'");
}

}  // namespace of

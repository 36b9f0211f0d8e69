#include "openflipper/core/value.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "openflipper/core/errors.h"

namespace of {

namespace {

constexpr const char* kTypeNames[] = {"None", "bool", "int", "float", "str", "object", "list[int]", "list[float]", "dict", "array"};
static_assert(std::size(kTypeNames) == std::variant_size_v<Value>);

std::string base64(const std::byte* data, size_t n) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    for (size_t i = 0; i < n; i += 3) {
        uint32_t w = uint32_t(data[i]) << 16;
        if (i + 1 < n) w |= uint32_t(data[i + 1]) << 8;
        if (i + 2 < n) w |= uint32_t(data[i + 2]);
        out += digits[(w >> 18) & 63];
        out += digits[(w >> 12) & 63];
        out += i + 1 < n ? digits[(w >> 6) & 63] : '=';
        out += i + 2 < n ? digits[w & 63] : '=';
    }
    return out;
}

}  // namespace

ValueType type_of(const Value& v) { return ValueType(v.index()); }

const char* value_type_name(ValueType t) { return kTypeNames[int(t)]; }

ValueType parse_value_type(const std::string& name) {
    for (size_t t = 0; t < std::size(kTypeNames); ++t)
        if (name == kTypeNames[t]) return ValueType(t);
    std::string known;
    for (auto* n : kTypeNames) known += (known.empty() ? "" : ", ") + std::string(n);
    throw InvalidInput("unknown parameter type '" + name + "' (one of: " + known + ")");
}

static std::string double_literal(double d) {
    if (std::isnan(d)) return "float('nan')";
    if (std::isinf(d)) return d > 0 ? "float('inf')" : "float('-inf')";
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);  // shortest round-trip form
    std::string s(buf, end);
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";
    return s;
}

std::string python_string_literal(const std::string& s) {
    std::string out = "'";
    for (unsigned char c : s) {
        if (c == '\\' || c == '\'') {
            out += '\\';
            out += char(c);
        } else if (c == '\n') {
            out += "\\n";
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        } else {
            out += char(c);
        }
    }
    return out + "'";
}

std::string python_literal(const Value& v) {
    struct Visitor {
        std::string operator()(std::monostate) const { return "None"; }
        std::string operator()(bool b) const { return b ? "True" : "False"; }
        std::string operator()(int64_t i) const { return std::to_string(i); }
        std::string operator()(double d) const { return double_literal(d); }
        std::string operator()(const std::string& s) const { return python_string_literal(s); }
        std::string operator()(const ObjectRef& r) const { return "scene.object(" + std::to_string(r.id) + ")"; }
        std::string operator()(const std::vector<int64_t>& l) const {
            std::string s = "[";
            for (size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + std::to_string(l[i]);
            return s + "]";
        }
        std::string operator()(const std::vector<double>& l) const {
            std::string s = "[";
            for (size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + double_literal(l[i]);
            return s + "]";
        }
        std::string operator()(const ValueDict& d) const {
            std::string s = "{";
            bool first = true;
            for (auto& [k, x] : d) {
                s += (first ? "" : ", ") + python_string_literal(k) + ": " + python_literal(x);
                first = false;
            }
            return s + "}";
        }
        std::string operator()(const NdArray& a) const {
            std::string shape = "(";
            for (size_t i = 0; i < a.shape.size(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape[i]);
            shape += a.shape.size() == 1 ? ",)" : ")";
            return "of.array('" + std::string(dtype_name(a.dtype)) + "', " + shape + ", '" + base64(a.data(), a.nbytes()) + "')";
        }
    };
    return std::visit(Visitor{}, v);
}

std::string python_literal(const Scalar& v) {
    return std::visit([](const auto& x) { return python_literal(Value(x)); }, v);
}

}  // namespace of

#include "openflipper/core/value.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "openflipper/core/array_codec.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/text.h"

namespace of {

namespace {

constexpr const char* kTypeNames[] = {"None", "bool", "int", "float", "str", "object", "list[int]", "list[float]", "dict", "array"};
static_assert(std::size(kTypeNames) == std::variant_size_v<Value>);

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

std::string python_string_literal(const std::string& s) { return python_str_literal(s); }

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
        std::string operator()(const NdArray& a) const { return array_literal(a); }
    };
    return std::visit(Visitor{}, v);
}

std::string python_literal(const Scalar& v) {
    return std::visit([](const auto& x) { return python_literal(Value(x)); }, v);
}

}  // namespace of

#include "openflipper/core/value.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace of {

ValueType type_of(const Value& v) { return ValueType(v.index()); }

const char* value_type_name(ValueType t) {
    static const char* names[] = {"None", "bool", "int", "float", "str", "object", "list[int]", "list[float]", "dict"};
    return names[int(t)];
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
        std::string operator()(const NumberDict& d) const {
            std::string s = "{";
            bool first = true;
            for (auto& [k, x] : d) {
                s += (first ? "" : ", ") + python_string_literal(k) + ": " + double_literal(x);
                first = false;
            }
            return s + "}";
        }
    };
    return std::visit(Visitor{}, v);
}

}  // namespace of

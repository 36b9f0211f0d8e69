#include "openflipper/core/command_script.h"

#include <algorithm>
#include <iterator>

#include "openflipper/core/array_codec.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/text.h"

namespace of {

namespace {

constexpr const char* kKeywords[] = {"False", "None",   "True",    "and",      "as",     "assert", "async",
                                     "await", "break",  "class",   "continue", "def",    "del",    "elif",
                                     "else",  "except", "finally", "for",      "from",   "global", "if",
                                     "import", "in",    "is",      "lambda",   "nonlocal", "not",  "or",
                                     "pass",  "raise",  "return",  "try",      "while",  "with",   "yield"};

std::string object_expr(ObjectId id) { return "scene.object(" + std::to_string(id) + ")"; }

std::string ref_or_none(const Value& v) {
    if (auto* r = std::get_if<ObjectRef>(&v)) return object_expr(r->id);
    return "None";
}

std::string update_expr(int64_t bits) {
    if (uint32_t(bits) == uint32_t(UpdateType::All)) return "of.Update.ALL";
    if (bits == 0) return "of.Update.NONE";
    constexpr uint32_t kNamed = (1u << 11) - 1;  // GEOMETRY .. PARENT
    if ((uint32_t(bits) & ~kNamed) != 0 || bits < 0) return std::to_string(bits);
    std::string names = update_type_names(UpdateType(uint32_t(bits)));
    std::string out;
    for (size_t a = 0; a <= names.size();) {
        size_t b = std::min(names.find('|', a), names.size());
        out += (out.empty() ? "" : " | ") + std::string("of.Update.") + names.substr(a, b - a);
        a = b + 1;
    }
    return out;
}

std::string rows_literal(const NdArray& a) {  // a (4, 4) float64 transform as nested rows
    auto m = a.values<double>();
    std::string out = "[";
    for (size_t r = 0; r < 4; ++r) {
        out += r ? ", [" : "[";
        for (size_t c = 0; c < 4; ++c) out += (c ? ", " : "") + python_literal(Value(m[r * 4 + c]));
        out += "]";
    }
    return out + "]";
}

std::string literal(const Value& v, bool summary) {
    if (auto* a = std::get_if<NdArray>(&v); a && summary && a->size() > 16) return "<" + a->describe() + ">";
    return python_literal(v);
}

std::string property_literal(const std::string& name, const Value& v, bool summary) {
    if (name == "base_color") {
        if (auto* c = std::get_if<std::vector<double>>(&v)) {
            std::string out = "(";
            for (size_t i = 0; i < c->size(); ++i) out += (i ? ", " : "") + python_literal(Value((*c)[i]));
            return out + ")";
        }
    }
    if (name == "transform")
        if (auto* a = std::get_if<NdArray>(&v); a && a->shape == std::vector<int64_t>{4, 4} && a->dtype == DType::Float64)
            return rows_literal(*a);
    return literal(v, summary);
}

std::string plugin_expr(const std::string& plugin, const std::string& function) {
    std::string out = "scene.plugins";
    out += is_python_identifier(plugin) ? "." + plugin : "[" + python_str_literal(plugin) + "]";
    out += is_python_identifier(function) ? "." + function : "[" + python_str_literal(function) + "]";
    return out;
}

// key=value, ...; names that are not identifiers go into one **{...}.
std::string keyword_list(const std::vector<std::pair<std::string, std::string>>& kv) {
    std::string out, odd;
    for (auto& [k, v] : kv) {
        if (is_python_identifier(k)) out += (out.empty() ? "" : ", ") + k + "=" + v;
        else odd += (odd.empty() ? "" : ", ") + python_str_literal(k) + ": " + v;
    }
    if (!odd.empty()) out += (out.empty() ? "" : ", ") + std::string("**{") + odd + "}";
    return out;
}

bool is_dotted_identifier(const std::string& s) {
    size_t a = 0;
    while (a <= s.size()) {
        size_t b = std::min(s.find('.', a), s.size());
        if (!is_python_identifier(s.substr(a, b - a))) return false;
        a = b + 1;
    }
    return true;
}

const Value& param(const Command& c, const char* name) { return command_param(c, name); }

std::string line_without_comment(const Command& c, bool summary) {
    const std::string& op = c.op;
    if (op == "load") {
        std::string out = "scene.load(" + python_literal(param(c, "path"));
        if (auto* b = std::get_if<bool>(&param(c, "force_triangles")); b && *b) out += ", force_triangles=True";
        if (auto* t = std::get_if<std::string>(&param(c, "as_type")); t && !t->empty()) out += ", as_type=" + python_str_literal(*t);
        return out + ")";
    }
    if (op == "add") {
        if (!c.object) throw InvalidInput("add command without the object's data");
        std::string arrays = "{";
        for (auto& [k, a] : c.object->arrays)
            arrays += (arrays.size() > 1 ? ", " : "") + python_str_literal(k) + ": " + (summary ? literal(a, true) : array_literal(a));
        arrays += "}";
        std::vector<std::pair<std::string, std::string>> props;
        for (auto& [k, v] : c.params)
            if (k != "parent") props.push_back({k, property_literal(k, v, summary)});
        std::string obj = "of.decode_object(" + python_str_literal(c.object->type) + ", " + arrays + ", " +
                          python_literal(Value(c.object->attributes));
        std::string kw = keyword_list(props);
        obj += (kw.empty() ? "" : ", " + kw) + ")";
        auto parent = c.params.find("parent");
        std::string tail = parent != c.params.end() && std::holds_alternative<ObjectRef>(parent->second)
                               ? ", parent=" + ref_or_none(parent->second)
                               : "";
        return "scene.add(" + obj + tail + ")";
    }
    if (op == "remove") return "scene.remove(" + ref_or_none(param(c, "object")) + ")";
    if (op == "clear") return "scene.clear()";
    if (op == "set_parent")
        return "scene.set_parent(" + ref_or_none(param(c, "object")) + ", " + ref_or_none(param(c, "group")) + ")";
    if (op == "set") {
        const std::string& name = command_string(c, "property");
        return ref_or_none(param(c, "object")) + "." + name + " = " + property_literal(name, param(c, "value"), summary);
    }
    if (op == "set_array")
        return ref_or_none(param(c, "object")) + ".set_array(" + python_literal(param(c, "name")) + ", " +
               literal(param(c, "value"), summary) + ")";
    if (op == "write") {
        const std::string& name = command_string(c, "name");
        if (!is_dotted_identifier(name)) throw InvalidInput("write command of an array named " + python_str_literal(name));
        return ref_or_none(param(c, "object")) + "." + name + "[:] = " + literal(param(c, "value"), summary);
    }
    if (op == "update") {
        auto* bits = std::get_if<int64_t>(&param(c, "what"));
        return ref_or_none(param(c, "object")) + ".update(" + (bits ? update_expr(*bits) : python_literal(param(c, "what"))) + ")";
    }
    if (op == "undo" || op == "redo") return "scene." + op + "(" + ref_or_none(param(c, "object")) + ")";
    if (op == "backup")
        return "scene.backup(" + ref_or_none(param(c, "object")) + ", " + python_literal(param(c, "description")) + ")";
    if (op == "call") {
        const std::string& plugin = command_string(c, "plugin");
        const std::string& function = command_string(c, "function");
        // In the order of the function's parameters where it is registered (obj first), else by name.
        std::vector<std::string> order;
        if (FunctionRegistry::instance().has(plugin, function))
            for (auto& p : FunctionRegistry::instance().get(plugin, function).params) order.push_back(p.name);
        for (auto& [k, _] : c.args)
            if (std::find(order.begin(), order.end(), k) == order.end()) order.push_back(k);
        std::vector<std::pair<std::string, std::string>> kv;
        for (auto& k : order)
            if (auto it = c.args.find(k); it != c.args.end()) kv.push_back({k, literal(it->second, summary)});
        return plugin_expr(plugin, function) + "(" + keyword_list(kv) + ")";
    }
    throw InvalidInput("no script form for a command '" + to_utf8(op) + "'");
}

}  // namespace

bool is_python_identifier(const std::string& s) {
    if (s.empty() || !is_utf8(s)) return false;
    for (size_t i = 0; i < s.size(); ++i) {
        auto ch = static_cast<unsigned char>(s[i]);
        bool ok = ch == '_' || (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (i > 0 && ch >= '0' && ch <= '9');
        if (!ok) return false;  // ASCII identifiers only: what every reader of the log can type
    }
    return std::find_if(std::begin(kKeywords), std::end(kKeywords), [&](const char* k) { return s == k; }) == std::end(kKeywords);
}

std::string script_line(const Command& c, bool summary) {
    std::string line = line_without_comment(c, summary);
    if (!c.created.empty()) {
        line += "  # creates ";
        for (size_t i = 0; i < c.created.size(); ++i) line += (i ? ", " : "") + object_expr(c.created[i]);
    }
    return line;
}

}  // namespace of

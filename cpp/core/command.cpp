#include "openflipper/core/command.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "openflipper/core/array_codec.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/text.h"

namespace of {

using json = nlohmann::json;

namespace {

constexpr const char* kOps[] = {"load",  "add",       "remove", "clear", "set_parent", "set", "set_array",
                                "write", "update",    "undo",   "redo",  "backup",     "call"};

json double_to_json(double d) {
    if (std::isnan(d)) return {{"float", "nan"}};
    if (std::isinf(d)) return {{"float", d > 0 ? "inf" : "-inf"}};
    return d;
}

double double_from_json(const json& j) {
    if (j.is_number()) return j.get<double>();
    if (j.is_object() && j.size() == 1 && j.contains("float") && j["float"].is_string()) {
        const std::string& s = j["float"].get_ref<const std::string&>();
        if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
        if (s == "inf") return std::numeric_limits<double>::infinity();
        if (s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    throw InvalidInput("expected a number, got " + j.dump().substr(0, 80));
}

int64_t int_from_json(const json& j) {
    if (j.is_number_unsigned() && j.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max()))
        throw InvalidInput("the integer " + j.dump() + " does not fit 64 bits");
    if (!j.is_number_integer()) throw InvalidInput("expected an integer, got " + j.dump().substr(0, 80));
    return j.get<int64_t>();
}

json string_to_json(const std::string& s) {
    if (is_utf8(s)) return s;
    return {{"bytes", base64_encode(s.data(), s.size())}};
}

json scalar_to_json(const Scalar& s) {
    return std::visit([](const auto& x) { return value_to_json(Value(x)); }, s);
}

Scalar scalar_from_json(const json& j) {
    Value v = value_from_json(j);
    return std::visit(
        [&](auto&& x) -> Scalar {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::monostate> || std::is_same_v<T, bool> || std::is_same_v<T, int64_t> ||
                          std::is_same_v<T, double> || std::is_same_v<T, std::string>)
                return x;
            else
                throw InvalidInput("a dict value must be None, bool, int, float or str, got " + j.dump().substr(0, 80));
        },
        std::move(v));
}

json args_to_json(const Args& a) {
    json out = json::object();
    for (auto& [k, v] : a) out[k] = value_to_json(v);
    return out;
}

Args args_from_json(const json& j, const char* what) {
    if (j.is_null()) return {};
    if (!j.is_object()) throw InvalidInput(std::string("command: '") + what + "' must be an object");
    Args out;
    for (auto& [k, v] : j.items()) {
        try {
            out[k] = value_from_json(v);
        } catch (const InvalidInput& e) {
            throw InvalidInput(std::string("command: ") + what + " '" + k + "': " + e.what());
        }
    }
    return out;
}

}  // namespace

bool is_known_op(std::string_view op) {
    for (const char* k : kOps)
        if (op == k) return true;
    return false;
}

json value_to_json(const Value& v) {
    struct Visitor {
        json operator()(std::monostate) const { return nullptr; }
        json operator()(bool b) const { return b; }
        json operator()(int64_t i) const { return i; }
        json operator()(double d) const { return double_to_json(d); }
        json operator()(const std::string& s) const { return string_to_json(s); }
        json operator()(const ObjectRef& r) const { return {{"object", r.id}}; }
        json operator()(const std::vector<int64_t>& l) const { return {{"list[int]", l}}; }
        json operator()(const std::vector<double>& l) const {
            json a = json::array();
            for (double d : l) a.push_back(double_to_json(d));
            return {{"list[float]", a}};
        }
        json operator()(const ValueDict& d) const {
            json o = json::object();
            for (auto& [k, x] : d) o[k] = scalar_to_json(x);
            return {{"dict", o}};
        }
        json operator()(const NdArray& a) const { return {{"array", encode_array(a)}}; }
    };
    return std::visit(Visitor{}, v);
}

Value value_from_json(const json& j) {
    if (j.is_null()) return std::monostate{};
    if (j.is_boolean()) return j.get<bool>();
    if (j.is_number_integer()) return int_from_json(j);
    if (j.is_number_float()) return j.get<double>();
    if (j.is_string()) return j.get<std::string>();
    if (j.is_object() && j.size() == 1) {
        const std::string& key = j.begin().key();
        const json& x = j.begin().value();
        if (key == "float") return double_from_json(j);
        if (key == "bytes" && x.is_string()) return base64_decode(x.get_ref<const std::string&>());
        if (key == "object") {
            int64_t id = int_from_json(x);
            if (id < 1 || id > std::numeric_limits<ObjectId>::max()) throw InvalidInput("object id " + x.dump() + " out of range");
            return ObjectRef{ObjectId(id)};
        }
        if (key == "list[int]" && x.is_array()) {
            std::vector<int64_t> l;
            for (auto& e : x) l.push_back(int_from_json(e));
            return l;
        }
        if (key == "list[float]" && x.is_array()) {
            std::vector<double> l;
            for (auto& e : x) l.push_back(double_from_json(e));
            return l;
        }
        if (key == "dict" && x.is_object()) {
            ValueDict d;
            for (auto& [k, e] : x.items()) d[k] = scalar_from_json(e);
            return d;
        }
        if (key == "array") return decode_array(x);
    }
    throw InvalidInput("not a recorded value: " + j.dump().substr(0, 80));
}

ObjectId Command::target() const {
    auto it = params.find("object");
    if (it == params.end()) return kNoObject;
    auto* r = std::get_if<ObjectRef>(&it->second);
    return r ? r->id : kNoObject;
}

size_t Command::bytes() const {
    size_t n = sizeof(Command) + op.size();
    auto count = [&](const Args& a) {
        for (auto& [k, v] : a) {
            n += k.size() + sizeof(Value);
            if (auto* s = std::get_if<std::string>(&v)) n += s->size();
            else if (auto* l = std::get_if<std::vector<int64_t>>(&v)) n += l->size() * 8;
            else if (auto* d = std::get_if<std::vector<double>>(&v)) n += d->size() * 8;
            else if (auto* arr = std::get_if<NdArray>(&v)) n += arr->nbytes();
            else if (auto* m = std::get_if<ValueDict>(&v)) n += m->size() * 48;
        }
    };
    count(params);
    count(args);
    if (object)
        for (auto& [k, a] : object->arrays) n += k.size() + a.nbytes();
    return n;
}

std::string Command::label() const {
    auto str = [&](const char* k) {
        auto it = params.find(k);
        auto* s = it == params.end() ? nullptr : std::get_if<std::string>(&it->second);
        return s ? *s : std::string();
    };
    if (op == "call") return str("plugin") + "." + str("function");
    if (op == "set") return "set " + str("property");
    if (op == "set_array" || op == "write") return op + " " + str("name");
    if (op == "backup") return str("description");
    return op;
}

json command_to_json(const Command& c) {
    json j;
    j["seq"] = c.seq;
    j["op"] = c.op;
    j["params"] = args_to_json(c.params);
    if (c.op == "call") j["args"] = args_to_json(c.args);
    if (c.object) {
        json arrays = json::object();
        for (auto& [k, a] : c.object->arrays) arrays[k] = encode_array(a);
        json attrs = json::object();
        for (auto& [k, s] : c.object->attributes) attrs[k] = scalar_to_json(s);
        j["object"] = {{"type", c.object->type}, {"arrays", arrays}, {"attributes", attrs}};
    }
    j["created"] = c.created;
    return j;
}

Command command_from_json(const json& j) {
    if (!j.is_object()) throw InvalidInput("a command is a JSON object, got " + j.dump().substr(0, 80));
    Command c;
    if (j.contains("seq")) c.seq = uint64_t(std::max<int64_t>(0, int_from_json(j["seq"])));
    if (!j.contains("op") || !j["op"].is_string()) throw InvalidInput("command: no 'op'");
    c.op = j["op"].get<std::string>();
    if (!is_known_op(c.op)) {
        std::string known;
        for (const char* k : kOps) known += (known.empty() ? "" : ", ") + std::string(k);
        throw InvalidInput("command: unknown op '" + to_utf8(c.op) + "' (one of: " + known + ")");
    }
    for (auto& [k, _] : j.items())
        if (k != "seq" && k != "op" && k != "params" && k != "args" && k != "object" && k != "created")
            throw InvalidInput("command: unknown field '" + k + "'");
    const json params = j.value("params", json()), args = j.value("args", json());
    c.params = args_from_json(params, "parameter");
    c.args = args_from_json(args, "argument");
    if (j.contains("object") && !j["object"].is_null()) {
        const json& o = j["object"];
        if (!o.is_object() || !o.contains("type") || !o["type"].is_string())
            throw InvalidInput("command: 'object' must be {type, arrays, attributes}");
        EncodedObject e;
        e.type = o["type"].get<std::string>();
        const json arrays = o.value("arrays", json::object()), attributes = o.value("attributes", json::object());
        if (!arrays.is_object() || !attributes.is_object()) throw InvalidInput("command: the object's arrays and attributes must be objects");
        for (auto& [k, a] : arrays.items()) {
            try {
                e.arrays[k] = decode_array(a);
            } catch (const InvalidInput& err) {
                throw InvalidInput("command: array '" + k + "': " + err.what());
            }
        }
        for (auto& [k, v] : attributes.items()) e.attributes[k] = scalar_from_json(v);
        c.object = std::move(e);
    }
    if (j.contains("created")) {
        if (!j["created"].is_array()) throw InvalidInput("command: 'created' must be a list of ids");
        for (auto& id : j["created"]) c.created.push_back(ObjectId(int_from_json(id)));
    }
    return c;
}

std::string command_to_json_text(const Command& c) { return command_to_json(c).dump(); }

Command command_from_json_text(std::string_view text) {
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded()) throw InvalidInput("not a JSON command: " + to_utf8(text.substr(0, 80)));
    return command_from_json(j);
}

const Value& command_param(const Command& c, const std::string& name) {
    auto it = c.params.find(name);
    if (it == c.params.end()) throw InvalidInput("command '" + c.op + "' has no parameter '" + name + "'");
    return it->second;
}

ObjectId command_object(const Command& c, const std::string& name) {
    const Value& v = command_param(c, name);
    if (std::holds_alternative<std::monostate>(v)) return kNoObject;
    if (auto* r = std::get_if<ObjectRef>(&v)) return r->id;
    throw InvalidInput("command '" + c.op + "': parameter '" + name + "' must be an object");
}

const std::string& command_string(const Command& c, const std::string& name) {
    const Value& v = command_param(c, name);
    if (auto* s = std::get_if<std::string>(&v)) return *s;
    throw InvalidInput("command '" + c.op + "': parameter '" + name + "' must be a string");
}

}  // namespace of

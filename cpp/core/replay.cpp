#include "openflipper/core/replay.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/object_properties.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/text.h"
#include "openflipper/core/type_registry.h"

namespace of {

namespace {

bool flag(const Command& c, const std::string& name) {
    auto it = c.params.find(name);
    if (it == c.params.end() || std::holds_alternative<std::monostate>(it->second)) return false;
    if (auto* b = std::get_if<bool>(&it->second)) return *b;
    throw InvalidInput("command '" + c.op + "': parameter '" + name + "' must be True or False");
}

std::string text(const Command& c, const std::string& name) {
    auto it = c.params.find(name);
    if (it == c.params.end() || std::holds_alternative<std::monostate>(it->second)) return {};
    return command_string(c, name);
}

const NdArray& array_param(const Command& c, const std::string& name) {
    if (auto* a = std::get_if<NdArray>(&command_param(c, name))) return *a;
    throw InvalidInput("command '" + c.op + "': parameter '" + name + "' must be an array");
}

std::unique_ptr<DataObject> decoded(const Command& c) {
    if (!c.object) throw InvalidInput("the log holds no data for this object (its type had no encode hook when it was added)");
    const TypeHooks hooks = TypeRegistry::instance().get(c.object->type).hooks;  // names the known types if unknown
    if (!hooks.decode) throw InvalidInput("objects of type " + c.object->type + " cannot be rebuilt (the type has no decode hook)");
    std::unique_ptr<DataObject> obj = hooks.decode(*c.object);
    for (auto& [name, v] : c.params) {
        if (name == "parent") continue;
        if (!is_object_property(name)) throw InvalidInput("add: objects have no property '" + to_utf8(name) + "'");
        set_object_property(*obj, name, canonical_property(name, v));
    }
    return obj;
}

}  // namespace

ObjectId Replayer::map(ObjectId recorded) const {
    auto it = ids_.find(recorded);
    if (it == ids_.end())
        throw InvalidInput("the command refers to scene.object(" + std::to_string(recorded) +
                           "), which this replay did not create (a replay only acts on the objects its log creates)");
    return it->second;
}

void Replayer::bind(ObjectId recorded, ObjectId local) {
    if (!scene_.contains(local)) throw InvalidInput("replay: this scene holds no object " + std::to_string(local) + " to pair with");
    ids_[recorded] = local;
}

Value Replayer::mapped(const Value& v) const {
    if (auto* r = std::get_if<ObjectRef>(&v)) return ObjectRef{map(r->id)};
    return v;
}

Args Replayer::mapped(const Args& a) const {
    Args out;
    for (auto& [k, v] : a) out[k] = mapped(v);
    return out;
}

void Replayer::run(const Command& recorded) {
    Command c = recorded;
    c.params = mapped(recorded.params);
    c.args = mapped(recorded.args);
    const uint64_t before = scene_.recorder().last_seq();
    const std::string& op = c.op;
    if (op == "load") {
        FileOptions opts;
        opts.force_triangles = flag(c, "force_triangles");
        opts.prefer_type = text(c, "as_type");
        scene_.load(command_string(c, "path"), opts);
    } else if (op == "add") {
        auto parent = c.params.find("parent");
        ObjectId p = parent == c.params.end() ? kNoObject : command_object(c, "parent");
        scene_.add(decoded(c), p);
    } else if (op == "remove") {
        scene_.remove(command_object(c, "object"));
    } else if (op == "clear") {
        scene_.clear();
    } else if (op == "set_parent") {
        scene_.set_parent(command_object(c, "object"), command_object(c, "group"));
    } else if (op == "set") {
        scene_.set_property(command_object(c, "object"), command_string(c, "property"), command_param(c, "value"));
    } else if (op == "set_array" || op == "write") {
        scene_.set_array(command_object(c, "object"), command_string(c, "name"), array_param(c, "value"), op);
    } else if (op == "update") {
        auto* bits = std::get_if<int64_t>(&command_param(c, "what"));
        if (!bits || *bits < 0 || *bits > int64_t(UINT32_MAX)) throw InvalidInput("update: 'what' must be an Update bitmask");
        scene_.announce(command_object(c, "object"), UpdateType(uint32_t(*bits)));
    } else if (op == "undo") {
        scene_.undo(command_object(c, "object"));
    } else if (op == "redo") {
        scene_.redo(command_object(c, "object"));
    } else if (op == "backup") {
        scene_.backup(command_object(c, "object"), command_string(c, "description"));
    } else if (op == "call") {
        FunctionRegistry::instance().call(scene_, command_string(c, "plugin"), command_string(c, "function"), {}, c.args);
    } else {
        throw InvalidInput("cannot replay a command '" + to_utf8(op) + "'");
    }
    std::vector<ObjectId> made;
    if (auto last = scene_.recorder().last_recorded_here(); last && last->seq > before) made = last->created;
    if (made.size() != recorded.created.size())
        throw InvalidInput("the replayed command created " + std::to_string(made.size()) + " object(s) where the log says " +
                           std::to_string(recorded.created.size()));
    for (size_t i = 0; i < made.size(); ++i) ids_[recorded.created[i]] = made[i];
}

}  // namespace of

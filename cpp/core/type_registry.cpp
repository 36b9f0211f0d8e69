#include "openflipper/core/type_registry.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_interfaces.h"

namespace of {

TypeRegistry& TypeRegistry::instance() {
    static TypeRegistry registry;
    return registry;
}

void TypeRegistry::add(TypeInfo info) {
    if (types_.count(info.name)) throw PluginError("data type '" + info.name + "' is already registered");
    std::string name = info.name;
    note_registration("type", name);
    types_.emplace(std::move(name), std::move(info));
}

bool TypeRegistry::has(const std::string& name) const { return types_.count(name) != 0; }

const TypeInfo& TypeRegistry::get(const std::string& name) const {
    auto it = types_.find(name);
    if (it == types_.end()) throw InvalidInput("unknown data type '" + name + "'");
    return it->second;
}

std::vector<std::string> TypeRegistry::names() const {
    std::vector<std::string> out;
    for (auto& [n, _] : types_) out.push_back(n);
    return out;
}

}  // namespace of

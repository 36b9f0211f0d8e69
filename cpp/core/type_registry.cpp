#include "openflipper/core/type_registry.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_interfaces.h"

namespace of {

TypeRegistry& TypeRegistry::instance() {
    static TypeRegistry registry;
    return registry;
}

void TypeRegistry::add(TypeInfo info) {
    std::lock_guard lock(mutex_);
    if (types_.count(info.name)) throw PluginError("data type '" + info.name + "' is already registered");
    std::string name = info.name;
    note_registration("type", name);
    types_.emplace(std::move(name), std::move(info));
}

void TypeRegistry::remove(const std::string& name) {
    std::lock_guard lock(mutex_);
    types_.erase(name);
}

bool TypeRegistry::has(const std::string& name) const {
    std::lock_guard lock(mutex_);
    return types_.count(name) != 0;
}

TypeInfo& TypeRegistry::entry(const std::string& name) {
    auto it = types_.find(name);
    if (it == types_.end()) {
        std::string known;
        for (auto& [n, _] : types_) known += (known.empty() ? "" : ", ") + n;
        throw InvalidInput("unknown data type '" + name + "' (registered: " + (known.empty() ? "none" : known) + ")");
    }
    return it->second;
}

TypeInfo TypeRegistry::get(const std::string& name) const {
    std::lock_guard lock(mutex_);
    return const_cast<TypeRegistry*>(this)->entry(name);
}

std::vector<std::string> TypeRegistry::names() const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (auto& [n, _] : types_) out.push_back(n);
    return out;
}

void TypeRegistry::set_info(const std::string& name, std::function<ValueDict(const DataObject&)> fn) {
    std::lock_guard lock(mutex_);
    entry(name).hooks.info = std::move(fn);
}

void TypeRegistry::set_node(const std::string& name, std::shared_ptr<const NodeFactory> node) {
    std::lock_guard lock(mutex_);
    entry(name).hooks.node = std::move(node);
}

void TypeRegistry::set_gpu(const std::string& name, std::shared_ptr<const GpuGeometryBuilder> gpu) {
    std::lock_guard lock(mutex_);
    entry(name).hooks.gpu = std::move(gpu);
}

void TypeRegistry::set_selector(const std::string& name, std::shared_ptr<const sel::Selector> selector) {
    std::lock_guard lock(mutex_);
    entry(name).hooks.selector = std::move(selector);
}

void TypeRegistry::set_hooks(const std::string& name, TypeHooks hooks) {
    std::lock_guard lock(mutex_);
    entry(name).hooks = std::move(hooks);
}

}  // namespace of

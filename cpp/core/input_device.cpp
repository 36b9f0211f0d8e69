#include "openflipper/core/input_device.h"

#include <chrono>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_interfaces.h"

namespace of {

double device_clock() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

InputDeviceRegistry& InputDeviceRegistry::instance() {
    static InputDeviceRegistry registry;
    return registry;
}

void InputDeviceRegistry::add(InputDeviceKind kind) {
    if (kind.kind.empty() || !kind.create)
        throw InvalidInput("an input device kind needs a name and a create function");
    std::string name = kind.kind;
    {
        std::lock_guard lock(mutex_);
        for (const auto& k : kinds_)
            if (k->kind == name) throw InvalidInput("device kind '" + name + "' is already registered by " + k->plugin);
        kinds_.push_back(std::make_unique<InputDeviceKind>(std::move(kind)));
    }
    note_registration("device kind", name);
}

const InputDeviceKind* InputDeviceRegistry::find(const std::string& kind) const {
    std::lock_guard lock(mutex_);
    for (const auto& k : kinds_)
        if (k->kind == kind) return k.get();
    return nullptr;
}

std::vector<const InputDeviceKind*> InputDeviceRegistry::kinds() const {
    std::lock_guard lock(mutex_);
    std::vector<const InputDeviceKind*> out;
    for (const auto& k : kinds_) out.push_back(k.get());
    return out;
}

}  // namespace of

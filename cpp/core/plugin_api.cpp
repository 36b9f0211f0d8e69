#include "openflipper/core/plugin_api.h"

namespace of {

void PluginContext::add_file_format(FileFormat f) {
    f.plugin = info_.name;
    FileFormatRegistry::instance().add(std::move(f));
}

void PluginContext::add_function(FunctionSpec f) {
    if (f.plugin.empty()) f.plugin = info_.name;
    FunctionRegistry::instance().add(std::move(f));
}

void PluginContext::add_input_device(InputDeviceKind k) {
    k.plugin = info_.name;
    InputDeviceRegistry::instance().add(std::move(k));
}

}  // namespace of

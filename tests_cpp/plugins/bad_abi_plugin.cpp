// Exports an ABI version this build does not speak.
#include "openflipper/core/plugin_api.h"

OF_PLUGIN_EXPORT int openflipper_plugin_abi_version() { return OF_PLUGIN_ABI_VERSION + 998; }
OF_PLUGIN_EXPORT void openflipper_plugin_init(of::PluginContext*) {}

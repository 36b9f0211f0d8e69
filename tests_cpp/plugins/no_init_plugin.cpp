// Exports the ABI version but no init entry point.
#include "openflipper/core/plugin_api.h"

OF_PLUGIN_EXPORT int openflipper_plugin_abi_version() { return OF_PLUGIN_ABI_VERSION; }

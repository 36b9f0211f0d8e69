// References a symbol no library defines: dlopen(RTLD_NOW) fails.
#include "openflipper/core/plugin_api.h"

extern "C" int openflipper_symbol_that_does_not_exist();

static void init(of::PluginContext& ctx) { ctx.info().description = std::to_string(openflipper_symbol_that_does_not_exist()); }

OF_PLUGIN(init)

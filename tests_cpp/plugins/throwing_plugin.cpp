// Registers a function, then throws in init: the function must be removed again.
#include <stdexcept>

#include "openflipper/core/plugin_api.h"

static void init(of::PluginContext& ctx) {
    of::FunctionSpec f;
    f.name = "never";
    f.fn = [](of::FunctionCall&) -> of::Value { return {}; };
    ctx.add_function(f);
    throw std::runtime_error("deliberate failure in init");
}

OF_PLUGIN(init)

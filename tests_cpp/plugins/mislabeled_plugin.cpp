// A plug-in whose interfaces and registrations disagree: it declares
// Renderer and an interface no one knows, and registers only a function.
// It loads; the manager reports both.
#include "openflipper/core/plugin_api.h"

static void init(of::PluginContext& ctx) {
    ctx.info().description = "declares more than it registers";
    ctx.info().interfaces = {"Algorithm", "Renderer", "Teleporter"};
    of::FunctionSpec f;
    f.name = "noop";
    f.doc = "does nothing";
    f.changes_scene = false;
    f.fn = [](of::FunctionCall&) -> of::Value { return {}; };
    ctx.add_function(f);
}

OF_PLUGIN(init)

// A working test plug-in: registers echo.add(a, b).
#include "openflipper/core/plugin_api.h"

static void init(of::PluginContext& ctx) {
    ctx.info().description = "test plug-in";
    ctx.info().interfaces = {"Algorithm"};
    of::FunctionSpec f;
    f.name = "add";
    f.doc = "a + b";
    f.changes_scene = false;
    f.params = {of::required_param("a", of::ValueType::Double, "first"), of::param("b", of::ValueType::Double, "second", 1.0)};
    f.fn = [](of::FunctionCall& c) -> of::Value { return c.get_double("a") + c.get_double("b"); };
    ctx.add_function(f);
}

OF_PLUGIN(init)

// The spacenav device kind: a C++ plug-in of the InputDevice interface.
#include <filesystem>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "spacenav_driver.h"

namespace {

constexpr const char* kDefaultSocket = "/var/run/spnav.sock";

double full_scale_option(const of::Args& options) {
    double full_scale = 350.0;
    for (const auto& [key, value] : options) {
        if (key != "full_scale") throw of::InvalidInput("spacenav: unknown option '" + key + "' (known: full_scale)");
        if (auto* d = std::get_if<double>(&value)) full_scale = *d;
        else if (auto* i = std::get_if<int64_t>(&value)) full_scale = double(*i);
        else throw of::InvalidInput("spacenav: full_scale must be a number");
    }
    return full_scale;
}

void init(of::PluginContext& ctx) {
    ctx.info() = {"device_spacenav", "SpaceNavigator and other 3Dconnexion devices through spacenavd (libspnav)", "1.0",
                  {"InputDevice"}, true};
    of::InputDeviceKind kind;
    kind.kind = "spacenav";
    kind.description = "SpaceNavigator and other 3Dconnexion devices through spacenavd (libspnav)";
    kind.discover = [] {
        const char* env = std::getenv("SPNAV_SOCKET");
        std::string path = env && *env ? env : kDefaultSocket;
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) return std::vector<of::FoundDevice>{};
        return std::vector<of::FoundDevice>{{path, "spacenavd", "daemon socket"}};
    };
    kind.create = [](const std::string& address, const std::string& name, const of::Args& options) {
        return std::make_unique<of::spacenav::SpaceNavigatorDriver>(address, name, full_scale_option(options));
    };
    ctx.add_input_device(std::move(kind));
}

}  // namespace

OF_PLUGIN(init)

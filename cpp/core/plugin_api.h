#pragma once
// The C++ plug-in interface. A plug-in is a shared library that exports two
// C symbols (use OF_PLUGIN below):
//   int  openflipper_plugin_abi_version(void);   must return OF_PLUGIN_ABI_VERSION
//   void openflipper_plugin_init(of::PluginContext*);
// Lifecycle: the manager checks the ABI version, calls init once (the
// plug-in fills its info and registers types, file formats, functions...),
// and calls the shutdown hook, if set, before unloading.
#include <functional>
#include <string>
#include <vector>

#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/input_device.h"
#include "openflipper/core/logger.h"
#include "openflipper/core/type_registry.h"

#define OF_PLUGIN_ABI_VERSION 1

namespace of {

struct PluginInfo {
    std::string name;                     // unique, snake_case: "file_ply"
    std::string description;
    std::string version = "1.0";
    std::vector<std::string> interfaces;  // "File", "Algorithm", "Renderer", "PostProcessor", "Selection", ...
    bool batch_ok = true;                 // works without a GUI
};

class PluginContext {
public:
    explicit PluginContext(std::string path) : path_(std::move(path)) {}
    PluginInfo& info() { return info_; }
    const std::string& path() const { return path_; }

    // Registration helpers that tag what they register with the plug-in's name.
    void add_type(TypeInfo t) { TypeRegistry::instance().add(std::move(t)); }
    void add_file_format(FileFormat f);
    void add_function(FunctionSpec f);
    void add_input_device(InputDeviceKind k);
    void log(LogLevel level, const std::string& msg) { Logger::instance().log(level, info_.name, msg); }
    void on_shutdown(std::function<void()> fn) { shutdown_ = std::move(fn); }
    const std::function<void()>& shutdown_hook() const { return shutdown_; }

private:
    std::string path_;
    PluginInfo info_;
    std::function<void()> shutdown_;
};

}  // namespace of

#define OF_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
#define OF_PLUGIN(init_function)                                                           \
    OF_PLUGIN_EXPORT int openflipper_plugin_abi_version() { return OF_PLUGIN_ABI_VERSION; } \
    OF_PLUGIN_EXPORT void openflipper_plugin_init(of::PluginContext* ctx) { init_function(*ctx); }

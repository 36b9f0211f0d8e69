#include "openflipper/core/plugin_manager.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_interfaces.h"

namespace of {

namespace fs = std::filesystem;

const char* plugin_status_name(PluginStatus s) {
    switch (s) {
        case PluginStatus::Loaded: return "loaded";
        case PluginStatus::Skipped: return "skipped";
        default: return "failed";
    }
}

PluginManager& PluginManager::instance() {
    static PluginManager manager;
    return manager;
}

PluginManager::~PluginManager() {
    // Libraries stay mapped until process exit: registries may still hold
    // their function objects while static destructors run.
    for (auto& [_, lib] : libraries_) {
        if (lib.ctx && lib.ctx->shutdown_hook()) {
            try {
                lib.ctx->shutdown_hook()();
            } catch (...) {
            }
        }
    }
}

// of_plugin_<name>.so -> <name>: the file name is the plug-in's name, so
// duplicates are refused before any of its code runs.
static std::string plugin_name_from_path(const std::string& path) {
    std::string stem = fs::path(path).stem().string();
    const std::string prefix = "of_plugin_";
    return stem.rfind(prefix, 0) == 0 ? stem.substr(prefix.size()) : stem;
}

// Removes everything a plug-in registered that can be removed (its types
// stay: objects of them may exist).
static void unregister(const std::string& name) {
    FunctionRegistry::instance().remove_plugin(name);
    FileFormatRegistry::instance().remove_plugin(name);
}

bool PluginManager::fail(const std::string& path, const std::string& name, const std::string& reason, PluginStatus s) {
    PluginRecord rec;
    rec.info.name = name.empty() ? plugin_name_from_path(path) : name;
    rec.path = path;
    rec.status = s;
    rec.reason = reason;
    records_.push_back(rec);
    (s == PluginStatus::Failed ? Logger::instance().error("plugins", "plug-in " + rec.info.name + " (" + path + ") not loaded: " + reason)
                               : Logger::instance().info("plugins", "plug-in " + rec.info.name + " skipped: " + reason));
    return false;
}

int PluginManager::load_directory(const std::string& dir, bool batch_mode) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return 0;
    std::vector<std::string> files;
    for (auto& e : fs::directory_iterator(dir, ec)) {
        auto name = e.path().filename().string();
        if (name.rfind("of_plugin_", 0) == 0 && e.path().extension() == ".so") files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    int n = 0;
    for (auto& f : files) n += load_library(f, batch_mode) ? 1 : 0;
    return n;
}

bool PluginManager::load_library(const std::string& path, bool batch_mode) {
    std::lock_guard lock(mutex_);
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) return fail(path, "", std::string("cannot open library: ") + dlerror());
    using AbiFn = int (*)();
    using InitFn = void (*)(PluginContext*);
    auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "openflipper_plugin_abi_version"));
    auto init = reinterpret_cast<InitFn>(dlsym(handle, "openflipper_plugin_init"));
    if (!abi || !init) {
        dlclose(handle);
        return fail(path, "", std::string("missing entry point ") + (!abi ? "openflipper_plugin_abi_version" : "openflipper_plugin_init"));
    }
    if (int v = abi(); v != OF_PLUGIN_ABI_VERSION) {
        dlclose(handle);
        return fail(path, "", "ABI version " + std::to_string(v) + ", this build needs " + std::to_string(OF_PLUGIN_ABI_VERSION));
    }
    auto ctx = std::make_unique<PluginContext>(path);
    std::string name = plugin_name_from_path(path);
    if (libraries_.count(name) || is_loaded(name)) {
        dlclose(handle);
        return fail(path, name, "a plug-in named '" + name + "' is already loaded", PluginStatus::Failed);
    }
    ctx->info().name = name;
    RegistrationRecorder registrations;
    try {
        init(ctx.get());
    } catch (const std::exception& e) {
        unregister(name);
        // Keep the library mapped: it may have registered types we cannot unregister.
        return fail(path, name, std::string("exception in init: ") + e.what());
    }
    ctx->info().name = name;  // the file name is authoritative
    if (batch_mode && !ctx->info().batch_ok) {
        unregister(name);
        return fail(path, name, "needs a GUI (batch mode)", PluginStatus::Skipped);
    }
    PluginRecord rec;
    rec.info = ctx->info();
    rec.path = path;
    rec.status = PluginStatus::Loaded;
    rec.problems = interface_problems(rec.info.interfaces, registrations.registrations());
    for (auto& p : rec.problems) Logger::instance().warning("plugins", "plug-in " + name + " " + p);
    records_.push_back(rec);
    libraries_[name] = Library{handle, std::move(ctx)};
    Logger::instance().debug("plugins", "loaded " + name + " from " + path);
    return true;
}

void PluginManager::unload(const std::string& name) {
    std::lock_guard lock(mutex_);
    auto it = libraries_.find(name);
    if (it == libraries_.end()) throw PluginError("no C++ plug-in named '" + name + "' is loaded");
    if (it->second.ctx->shutdown_hook()) it->second.ctx->shutdown_hook()();
    unregister(name);
    libraries_.erase(it);
    forget(name);
}

void PluginManager::record(PluginRecord rec) {
    std::lock_guard lock(mutex_);
    for (auto& p : rec.problems) Logger::instance().warning("plugins", "plug-in " + rec.info.name + " " + p);
    if (rec.status == PluginStatus::Loaded) forget(rec.info.name);  // a reload replaces the old record
    records_.push_back(std::move(rec));
}

void PluginManager::forget(const std::string& name) {
    std::lock_guard lock(mutex_);
    std::erase_if(records_, [&](const PluginRecord& r) { return r.info.name == name && r.status == PluginStatus::Loaded; });
}

std::vector<PluginRecord> PluginManager::records() const {
    std::lock_guard lock(mutex_);
    return records_;
}

bool PluginManager::is_loaded(const std::string& name) const {
    std::lock_guard lock(mutex_);
    for (auto& r : records_)
        if (r.info.name == name && r.status == PluginStatus::Loaded) return true;
    return false;
}

}  // namespace of

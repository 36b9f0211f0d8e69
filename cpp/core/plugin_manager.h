#pragma once
// PluginManager: finds and loads C++ plug-ins (shared libraries) from
// search paths and keeps a record of every plug-in, C++ or Python, with its
// load status. A plug-in that fails (missing symbol, ABI mismatch, exception
// in init, duplicate name) is logged with the reason and skipped; one whose
// declared interfaces and registrations disagree loads, with a warning per
// problem in its record.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "openflipper/core/plugin_api.h"

namespace of {

enum class PluginStatus { Loaded, Failed, Skipped };

struct PluginRecord {
    PluginInfo info;
    std::string path;
    std::string language = "C++";  // or "Python"
    PluginStatus status = PluginStatus::Failed;
    std::string reason;             // why it failed or was skipped
    std::vector<std::string> problems;  // loaded, but its interfaces and registrations disagree (plugin_interfaces.h)
};

class PluginManager {
public:
    static PluginManager& instance();
    ~PluginManager();

    // Loads every of_plugin_*.so in dir (sorted by name); returns how many loaded.
    int load_directory(const std::string& dir, bool batch_mode = true);
    // Loads one library; returns false (and records why) on failure.
    bool load_library(const std::string& path, bool batch_mode = true);
    // Unloads a C++ plug-in: its functions and file formats are unregistered.
    void unload(const std::string& name);

    // Python plug-ins report themselves here so every front end sees one list.
    void record(PluginRecord rec);
    void forget(const std::string& name);

    std::vector<PluginRecord> records() const;
    bool is_loaded(const std::string& name) const;

private:
    struct Library {
        void* handle = nullptr;
        std::unique_ptr<PluginContext> ctx;
    };
    bool fail(const std::string& path, const std::string& name, const std::string& reason, PluginStatus s = PluginStatus::Failed);

    mutable std::recursive_mutex mutex_;
    std::vector<PluginRecord> records_;
    std::map<std::string, Library> libraries_;  // by plug-in name
};

const char* plugin_status_name(PluginStatus s);

}  // namespace of

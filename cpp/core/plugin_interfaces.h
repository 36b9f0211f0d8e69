#pragma once
// Plug-in interfaces and what declaring one means. A plug-in lists its
// interfaces (PluginInfo::interfaces); those with a registry behind them
// promise registrations during init: Algorithm and Script register
// functions, File file formats, Type data types, Renderer a renderer,
// PostProcessor a post-processor, Selection a selector. The registries
// report each registration (note_registration); while a RegistrationRecorder
// lives on a thread it collects them, so the plug-in manager can compare
// what a plug-in declared with what it registered and report the
// difference (a plug-in that declares Renderer and registers none, or an
// interface name no one knows).
#include <map>
#include <string>
#include <vector>

namespace of {

// kind -> names registered, e.g. {"function": {"decimater.decimate"}}.
using Registrations = std::map<std::string, std::vector<std::string>>;

// Called by every registry's add; a no-op unless a recorder lives on this thread.
void note_registration(const std::string& kind, const std::string& name);

// Collects the registrations made on this thread during its life (nests:
// the innermost collects).
class RegistrationRecorder {
public:
    RegistrationRecorder();
    ~RegistrationRecorder();
    RegistrationRecorder(const RegistrationRecorder&) = delete;
    RegistrationRecorder& operator=(const RegistrationRecorder&) = delete;
    const Registrations& registrations() const { return registered_; }
    void note(const std::string& kind, const std::string& name) { registered_[kind].push_back(name); }

private:
    Registrations registered_;
    RegistrationRecorder* outer_;
};

// Every interface name a plug-in may declare, in the order they are documented.
const std::vector<std::string>& known_interfaces();

// What is wrong between declared interfaces and registrations, one sentence
// each ("declares Renderer but registered no renderer"); empty when they agree.
std::vector<std::string> interface_problems(const std::vector<std::string>& interfaces, const Registrations& registered);

}  // namespace of

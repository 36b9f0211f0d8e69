#include "openflipper/core/plugin_interfaces.h"

#include <algorithm>

namespace of {

namespace {

thread_local RegistrationRecorder* current_recorder = nullptr;

struct Meaning {
    const char* interface;
    const char* kind;  // the registration it promises; nullptr: nothing a registry can check
};

// Script is Algorithm's twin (functions for scripts); Logging, Backup and
// Toolbox have no registry yet.
constexpr Meaning kMeanings[] = {
    {"Algorithm", "function"}, {"Script", "function"},     {"File", "file format"},  {"Type", "type"},
    {"Renderer", "renderer"},  {"PostProcessor", "post-processor"}, {"Selection", "selector"},
    {"InputDevice", "device kind"},  {"Logging", nullptr},       {"Backup", nullptr},      {"Toolbox", nullptr},
};

}  // namespace

void note_registration(const std::string& kind, const std::string& name) {
    if (current_recorder) current_recorder->note(kind, name);
}

RegistrationRecorder::RegistrationRecorder() : outer_(current_recorder) { current_recorder = this; }
RegistrationRecorder::~RegistrationRecorder() { current_recorder = outer_; }

const std::vector<std::string>& known_interfaces() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const Meaning& m : kMeanings) v.emplace_back(m.interface);
        return v;
    }();
    return names;
}

std::vector<std::string> interface_problems(const std::vector<std::string>& interfaces, const Registrations& registered) {
    std::vector<std::string> out;
    for (const std::string& name : interfaces) {
        const Meaning* m = std::find_if(std::begin(kMeanings), std::end(kMeanings), [&](const Meaning& x) { return name == x.interface; });
        if (m == std::end(kMeanings)) {
            std::string known;
            for (const std::string& k : known_interfaces()) known += (known.empty() ? "" : ", ") + k;
            out.push_back("declares an unknown interface '" + name + "' (known: " + known + ")");
        } else if (m->kind && !registered.count(m->kind)) {
            out.push_back("declares " + name + " but registered no " + m->kind);
        }
    }
    return out;
}

}  // namespace of

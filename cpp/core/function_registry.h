#pragma once
// FunctionRegistry: plug-ins register named functions with typed,
// documented parameters. Python (scene.plugins.<plugin>.<fn>), the CLI, the
// app's toolboxes and the network all call through here, and a call that
// changes the scene is recorded as one command of the scene (recorder.h).
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "openflipper/core/value.h"

namespace of {

class Scene;
class Progress;

struct ParamSpec {
    std::string name;
    ValueType type = ValueType::Double;
    std::string doc;
    Value default_value;                // monostate: no default
    bool required = false;              // must be given (no default)
    std::optional<double> min, max;     // numeric range, inclusive
    std::vector<std::string> choices;   // allowed strings
    std::string object_type;            // for Object params: required type name, or empty

    // Chainable refinements: param("factor", ValueType::Double, "...", 2.0).range(0, 10)
    ParamSpec& range(double lo, double hi) { min = lo; max = hi; return *this; }
    ParamSpec& at_least(double lo) { min = lo; return *this; }
    ParamSpec& one_of(std::vector<std::string> c) { choices = std::move(c); return *this; }
    ParamSpec& of_type(std::string t) { object_type = std::move(t); return *this; }

    // A range bound in the parameter's own type: an int for Int and IntList
    // parameters, so messages and front ends show 0, not 0.0.
    Value bound(double b) const {
        const bool ints = type == ValueType::Int || type == ValueType::IntList;
        return ints && std::floor(b) == b && std::fabs(b) < 9.0e15 ? Value(int64_t(b)) : Value(b);
    }
};

// An optional parameter (default_value monostate means "None").
inline ParamSpec param(std::string name, ValueType type, std::string doc, Value default_value = {}) {
    ParamSpec p;
    p.name = std::move(name);
    p.type = type;
    p.doc = std::move(doc);
    p.default_value = std::move(default_value);
    return p;
}
// A parameter the caller must give.
inline ParamSpec required_param(std::string name, ValueType type, std::string doc) {
    ParamSpec p = param(std::move(name), type, std::move(doc));
    p.required = true;
    return p;
}

using Args = std::map<std::string, Value>;

struct FunctionCall {
    Scene& scene;
    const Args& args;  // complete: defaults filled in, validated
    Progress& progress;

    // Typed access to an argument; throws InvalidInput on a type mismatch.
    int64_t get_int(const std::string& name) const;
    double get_double(const std::string& name) const;  // int arguments convert
    bool get_bool(const std::string& name) const;
    const std::string& get_string(const std::string& name) const;
    DataObject& get_object(const std::string& name) const;
    bool has(const std::string& name) const;  // given and not None
};

struct FunctionSpec {
    std::string plugin;      // "decimater"
    std::string name;        // "decimate"
    std::string doc;
    std::vector<ParamSpec> params;
    bool changes_scene = true;   // recorded (and replayed) when called
    bool long_running = false;   // the app and Python run it as a job
    std::function<Value(FunctionCall&)> fn;

    std::string qualified_name() const { return plugin + "." + name; }
};

// A 1-D array as int64 indices (other integer dtypes and whole floats
// converted). Throws InvalidInput naming `where` for a bool mask (never read
// as indices 0 and 1), a fraction or another shape.
std::vector<int64_t> int_list_of(const std::string& where, const NdArray& a);

class FunctionRegistry {
public:
    static FunctionRegistry& instance();

    void add(FunctionSpec spec);  // throws PluginError on a duplicate name
    void remove_plugin(const std::string& plugin);
    bool has(const std::string& plugin, const std::string& name) const;
    const FunctionSpec& get(const std::string& plugin, const std::string& name) const;
    std::vector<const FunctionSpec*> functions(const std::string& plugin = {}) const;
    std::vector<std::string> plugins() const;

    // Fills defaults and checks types, ranges and choices. Positional
    // arguments take parameters in declaration order. Throws InvalidInput
    // naming the function and parameter.
    Args bind(const FunctionSpec& spec, const std::vector<Value>& positional, const Args& keywords) const;

    // Binds, runs, and (for scene-changing functions) records the call as a
    // command of the scene (op "call", with the bound arguments).
    Value call(Scene& scene, const std::string& plugin, const std::string& name,
               const std::vector<Value>& positional, const Args& keywords, Progress* progress = nullptr) const;

    // fn runs after functions were added or a plug-in's removed (plug-ins
    // loaded, reloaded or unloaded), on the thread that changed them: the
    // app rebuilds its toolboxes and selection toolbar. Returns an id.
    int add_listener(std::function<void()> fn);
    void remove_listener(int id);

private:
    void notify() const;

    mutable std::mutex mutex_;
    std::map<std::string, FunctionSpec> functions_;  // key: plugin.name
    std::map<int, std::function<void()>> listeners_;
    int next_listener_ = 1;
};

}  // namespace of

#include "openflipper/core/function_registry.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/core/finite_positions.h"
#include "openflipper/core/plugin_interfaces.h"
#include "openflipper/core/progress.h"
#include "openflipper/core/recorder.h"
#include "openflipper/core/scene.h"

namespace of {

FunctionRegistry& FunctionRegistry::instance() {
    static FunctionRegistry registry;
    return registry;
}

// Names the callers' own machinery takes: scene.plugins.<p>.<f>(...) passes
// plugin and name to Scene._call and keeps background and progress for
// itself, so a parameter of one of these names could never be given.
static void check_parameter_names(const FunctionSpec& spec) {
    static const char* const kReserved[] = {"name", "plugin", "background", "progress"};
    for (const ParamSpec& p : spec.params)
        for (const char* r : kReserved)
            if (p.name == r)
                throw PluginError("function '" + spec.qualified_name() + "': a parameter may not be called '" + p.name +
                                  "' (reserved by the call machinery: name, plugin, background, progress); rename it, "
                                  "e.g. 'result_" + p.name + "'");
}

void FunctionRegistry::add(FunctionSpec spec) {
    check_parameter_names(spec);
    {
        std::lock_guard lock(mutex_);
        std::string key = spec.qualified_name();
        if (functions_.count(key)) throw PluginError("function '" + key + "' is already registered");
        note_registration("function", key);
        functions_.emplace(std::move(key), std::move(spec));
    }
    notify();
}

void FunctionRegistry::remove_plugin(const std::string& plugin) {
    {
        std::lock_guard lock(mutex_);
        // Kept, not freed: a call running on another thread (a reload while a
        // function runs) holds its entry until it returns. Reloads are rare
        // and an entry is small.
        static auto& retired = *new std::vector<decltype(functions_)::node_type>;
        for (auto it = functions_.begin(); it != functions_.end();)
            if (it->second.plugin == plugin) retired.push_back(functions_.extract(it++));
            else ++it;
    }
    notify();
}

int FunctionRegistry::add_listener(std::function<void()> fn) {
    std::lock_guard lock(mutex_);
    listeners_[next_listener_] = std::move(fn);
    return next_listener_++;
}

void FunctionRegistry::remove_listener(int id) {
    std::lock_guard lock(mutex_);
    listeners_.erase(id);
}

void FunctionRegistry::notify() const {
    std::vector<std::function<void()>> fns;
    {
        std::lock_guard lock(mutex_);
        for (auto& [_, fn] : listeners_) fns.push_back(fn);
    }
    for (auto& fn : fns) fn();
}

bool FunctionRegistry::has(const std::string& plugin, const std::string& name) const {
    std::lock_guard lock(mutex_);
    return functions_.count(plugin + "." + name) != 0;
}

const FunctionSpec& FunctionRegistry::get(const std::string& plugin, const std::string& name) const {
    std::lock_guard lock(mutex_);
    auto it = functions_.find(plugin + "." + name);
    if (it == functions_.end()) {
        std::string known;
        for (auto& [k, f] : functions_)
            if (f.plugin == plugin) known += (known.empty() ? "" : ", ") + f.name;
        throw InvalidInput("no function '" + name + "' in plug-in '" + plugin + "'" +
                           (known.empty() ? std::string(" (no such plug-in loaded)") : " (has: " + known + ")"));
    }
    return it->second;
}

std::vector<const FunctionSpec*> FunctionRegistry::functions(const std::string& plugin) const {
    std::lock_guard lock(mutex_);
    std::vector<const FunctionSpec*> out;
    for (auto& [_, f] : functions_)
        if (plugin.empty() || f.plugin == plugin) out.push_back(&f);
    return out;
}

std::vector<std::string> FunctionRegistry::plugins() const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (auto& [_, f] : functions_)
        if (out.empty() || out.back() != f.plugin) out.push_back(f.plugin);
    return out;
}

// A numpy array given for a list parameter: 1-D integers for list[int],
// 1-D numbers for list[float]. A bool mask is not an index list: refused,
// never read as indices 0 and 1.
static Value coerce_array(const std::string& where, ValueType want, const NdArray& a) {
    if (want == ValueType::Array) return a;
    if (want != ValueType::IntList && want != ValueType::DoubleList)
        throw InvalidInput(where + ": expected " + value_type_name(want) + ", got an array " + a.describe());
    if (a.shape.size() != 1) throw InvalidInput(where + ": expected a 1-D list, got an array " + a.describe());
    if (a.dtype == DType::Bool)
        throw InvalidInput(where + ": got a bool mask " + a.describe() + " where " + value_type_name(want) +
                           " is expected (pass indices, e.g. numpy.flatnonzero(mask))");
    if (want == ValueType::DoubleList) return a.converted<double>();
    if (a.dtype == DType::Float32 || a.dtype == DType::Float64) {
        std::vector<double> d = a.converted<double>();
        std::vector<int64_t> out(d.size());
        for (size_t i = 0; i < d.size(); ++i) {
            if (!(std::floor(d[i]) == d[i]) || std::fabs(d[i]) > 9.0e15)
                throw InvalidInput(where + ": element " + std::to_string(i) + " = " + python_literal(Value(d[i])) +
                                   " is not an integer");
            out[i] = int64_t(d[i]);
        }
        return out;
    }
    return a.converted<int64_t>();
}

std::vector<int64_t> int_list_of(const std::string& where, const NdArray& a) {
    return std::get<std::vector<int64_t>>(coerce_array(where, ValueType::IntList, a));
}

// Converts v to the parameter's type where that is lossless (int -> float,
// int list -> float list); throws otherwise.
static Value coerce(const FunctionSpec& spec, const ParamSpec& p, const Value& v) {
    std::string where = spec.qualified_name() + "(" + p.name + "=...)";
    ValueType t = type_of(v);
    if (t == ValueType::None) {
        if (p.required) throw InvalidInput(where + ": parameter '" + p.name + "' is required");
        return v;
    }
    if (t == p.type) return v;
    if (p.type == ValueType::Double && t == ValueType::Int) return double(std::get<int64_t>(v));
    if (p.type == ValueType::Int && t == ValueType::Double) {
        double d = std::get<double>(v);
        // int64_t(d) is undefined beyond the int64 range: 1e300 must not become some other index.
        if (std::floor(d) == d && std::fabs(d) < 9223372036854775808.0) return int64_t(d);
        if (std::floor(d) == d)
            throw InvalidInput(where + ": " + python_literal(Value(d)) + " is beyond the 64-bit integer range (-2**63 .. 2**63-1)");
    }
    if (p.type == ValueType::DoubleList && t == ValueType::IntList) {
        auto& l = std::get<std::vector<int64_t>>(v);
        return std::vector<double>(l.begin(), l.end());
    }
    if (p.type == ValueType::IntList && t == ValueType::DoubleList && std::get<std::vector<double>>(v).empty())
        return std::vector<int64_t>{};
    if (t == ValueType::Array) return coerce_array(where, p.type, std::get<NdArray>(v));
    if (p.type == ValueType::Array && t == ValueType::IntList) {
        auto& l = std::get<std::vector<int64_t>>(v);
        return NdArray::copy_of(l.data(), {int64_t(l.size())});
    }
    if (p.type == ValueType::Array && t == ValueType::DoubleList) {
        auto& l = std::get<std::vector<double>>(v);
        return NdArray::copy_of(l.data(), {int64_t(l.size())});
    }
    throw InvalidInput(where + ": expected " + value_type_name(p.type) + ", got " + value_type_name(t));
}

static void check_range(const FunctionSpec& spec, const ParamSpec& p, const Value& v) {
    std::string where = spec.qualified_name() + ": parameter '" + p.name + "'";
    double x = 0;
    if (auto* i = std::get_if<int64_t>(&v)) x = double(*i);
    else if (auto* d = std::get_if<double>(&v)) x = *d;
    else if (auto* s = std::get_if<std::string>(&v)) {
        if (!p.choices.empty()) {
            for (auto& c : p.choices)
                if (c == *s) return;
            std::string list;
            for (auto& c : p.choices) list += (list.empty() ? "" : ", ") + c;
            throw InvalidInput(where + " is '" + *s + "', must be one of: " + list);
        }
        return;
    } else {
        return;
    }
    if (std::isnan(x)) throw InvalidInput(where + " is NaN");
    if (std::isinf(x)) throw InvalidInput(where + " is " + python_literal(v) + "; numbers must be finite");
    if (p.min && x < *p.min) throw InvalidInput(where + " = " + python_literal(v) + " is below its minimum " + python_literal(p.bound(*p.min)));
    if (p.max && x > *p.max) throw InvalidInput(where + " = " + python_literal(v) + " is above its maximum " + python_literal(p.bound(*p.max)));
}

Args FunctionRegistry::bind(const FunctionSpec& spec, const std::vector<Value>& positional, const Args& keywords) const {
    if (positional.size() > spec.params.size())
        throw InvalidInput(spec.qualified_name() + " takes " + std::to_string(spec.params.size()) + " arguments, got " +
                           std::to_string(positional.size()));
    Args given;
    for (size_t i = 0; i < positional.size(); ++i) given[spec.params[i].name] = positional[i];
    for (auto& [k, v] : keywords) {
        bool known = false;
        for (auto& p : spec.params) known = known || p.name == k;
        if (!known) {
            std::string names;
            for (auto& p : spec.params) names += (names.empty() ? "" : ", ") + p.name;
            throw InvalidInput(spec.qualified_name() + " has no parameter '" + k + "' (parameters: " + names + ")");
        }
        if (given.count(k)) throw InvalidInput(spec.qualified_name() + ": parameter '" + k + "' given twice");
        given[k] = v;
    }
    Args bound;
    for (auto& p : spec.params) {
        auto it = given.find(p.name);
        Value v = it != given.end() ? it->second : p.default_value;
        v = coerce(spec, p, v);
        check_range(spec, p, v);
        bound[p.name] = v;
    }
    return bound;
}

namespace {

// A changing call on an object waits for the object's running changes
// (background jobs) and holds off new ones until its command is recorded.
std::vector<std::unique_lock<std::recursive_mutex>> lock_changed_objects(Scene& scene, const FunctionSpec& spec,
                                                                          const Args& bound) {
    std::vector<std::unique_lock<std::recursive_mutex>> locks;
    if (!spec.changes_scene) return locks;
    std::vector<ObjectId> ids;
    for (auto& [_, v] : bound)
        if (auto* ref = std::get_if<ObjectRef>(&v)) ids.push_back(ref->id);
    std::sort(ids.begin(), ids.end());  // one order for all: no deadlock
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (ObjectId id : ids) locks.push_back(scene.backups().lock_changes(id));
    return locks;
}

}  // namespace

Value FunctionRegistry::call(Scene& scene, const std::string& plugin, const std::string& name,
                             const std::vector<Value>& positional, const Args& keywords, Progress* progress) const {
    const FunctionSpec& spec = get(plugin, name);  // stays valid if a reload removes it meanwhile (remove_plugin)
    Args bound = bind(spec, positional, keywords);
    for (auto& p : spec.params) {
        auto* ref = std::get_if<ObjectRef>(&bound[p.name]);
        if (!ref) continue;
        DataObject& obj = scene.object(ref->id);  // throws for unknown / deleted ids
        if (!p.object_type.empty() && obj.type_name() != p.object_type)
            throw InvalidInput(spec.qualified_name() + ": parameter '" + p.name + "' needs a " + p.object_type +
                               ", got a " + obj.type_name());
        require_finite_positions(obj, spec.qualified_name() + ": parameter '" + p.name + "'");
    }
    // The call's command reproduces everything it does: changes made inside
    // it (loads, adds, other calls) are part of it, not recorded again.
    Recorder::Scope scope(scene.recorder());
    // cppcheck-suppress unreadVariable ; held, not read: the locks last the call and its recording
    const auto changing = lock_changed_objects(scene, spec, bound);
    NullProgress null_progress;
    FunctionCall call{scene, bound, progress ? *progress : null_progress};
    // cppcheck-suppress danglingTemporaryLifetime ; call.progress binds an lvalue (*progress or null_progress), no temporary
    Value result = spec.fn(call);
    if (spec.changes_scene) {
        Command c;
        c.op = "call";
        c.params = {{"plugin", spec.plugin}, {"function", spec.name}};
        c.args = bound;
        scope.record(std::move(c));
    }
    return result;
}

static const Value& arg(const FunctionCall& c, const std::string& name) {
    auto it = c.args.find(name);
    if (it == c.args.end()) throw InvalidInput("no argument '" + name + "'");
    return it->second;
}

int64_t FunctionCall::get_int(const std::string& name) const {
    auto& v = arg(*this, name);
    if (auto* i = std::get_if<int64_t>(&v)) return *i;
    throw InvalidInput("argument '" + name + "' is not an int");
}

double FunctionCall::get_double(const std::string& name) const {
    auto& v = arg(*this, name);
    if (auto* d = std::get_if<double>(&v)) return *d;
    if (auto* i = std::get_if<int64_t>(&v)) return double(*i);
    throw InvalidInput("argument '" + name + "' is not a number");
}

bool FunctionCall::get_bool(const std::string& name) const {
    auto& v = arg(*this, name);
    if (auto* b = std::get_if<bool>(&v)) return *b;
    throw InvalidInput("argument '" + name + "' is not a bool");
}

const std::string& FunctionCall::get_string(const std::string& name) const {
    auto& v = arg(*this, name);
    if (auto* s = std::get_if<std::string>(&v)) return *s;
    throw InvalidInput("argument '" + name + "' is not a string");
}

DataObject& FunctionCall::get_object(const std::string& name) const {
    auto& v = arg(*this, name);
    if (auto* r = std::get_if<ObjectRef>(&v)) return scene.object(r->id);
    throw InvalidInput("argument '" + name + "' is not an object");
}

bool FunctionCall::has(const std::string& name) const {
    auto it = args.find(name);
    return it != args.end() && !std::holds_alternative<std::monostate>(it->second);
}

}  // namespace of

#pragma once
// ScriptLog: the Python lines that reproduce every scene-changing call, in
// order. Replaying them on a fresh scene gives the same result.
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace of {

class ScriptLog {
public:
    void append(const std::string& line);
    std::vector<std::string> lines() const;
    void clear();
    // While suspended (e.g. inside a function that itself is logged),
    // appends from the suspending thread are dropped. Per thread: a
    // background job's call must not silence the changes made meanwhile
    // on the Python thread.
    void suspend();
    void resume();
    bool suspended() const;
    // Called after each append (the scene publishes a ScriptCommand event).
    void set_listener(std::function<void(const std::string&)> fn) { listener_ = std::move(fn); }

private:
    mutable std::mutex mutex_;
    std::vector<std::string> lines_;
    std::function<void(const std::string&)> listener_;
};

// Suspends a log for a scope.
class ScriptLogPause {
public:
    explicit ScriptLogPause(ScriptLog& log) : log_(log) { log_.suspend(); }
    ~ScriptLogPause() { log_.resume(); }
    ScriptLogPause(const ScriptLogPause&) = delete;
    ScriptLogPause& operator=(const ScriptLogPause&) = delete;

private:
    ScriptLog& log_;
};

}  // namespace of

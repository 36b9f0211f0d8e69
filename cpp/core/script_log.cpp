#include "openflipper/core/script_log.h"

#include <algorithm>

namespace of {

namespace {

// The logs this thread has suspended (one entry per open pause).
thread_local std::vector<const ScriptLog*> t_suspended;

}  // namespace

void ScriptLog::suspend() { t_suspended.push_back(this); }

void ScriptLog::resume() {
    auto it = std::find(t_suspended.rbegin(), t_suspended.rend(), this);
    if (it != t_suspended.rend()) t_suspended.erase(std::next(it).base());
}

bool ScriptLog::suspended() const {
    return std::find(t_suspended.begin(), t_suspended.end(), this) != t_suspended.end();
}

void ScriptLog::append(const std::string& line) {
    if (suspended()) return;
    {
        std::lock_guard lock(mutex_);
        lines_.push_back(line);
    }
    if (listener_) listener_(line);
}

std::vector<std::string> ScriptLog::lines() const {
    std::lock_guard lock(mutex_);
    return lines_;
}

void ScriptLog::clear() {
    std::lock_guard lock(mutex_);
    lines_.clear();
}

}  // namespace of

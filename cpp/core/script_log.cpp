#include "openflipper/core/script_log.h"

namespace of {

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

#include "openflipper/core/logger.h"

#include <cstdio>

#include "openflipper/core/text.h"

namespace of {

Logger& Logger::instance() {
    static Logger logger;
    return logger;
}

static int level_slot(LogLevel l) {
    switch (l) {
        case LogLevel::Debug: return 0;
        case LogLevel::Info: return 1;
        case LogLevel::Warning: return 2;
        default: return 3;
    }
}

void Logger::log(LogLevel level, const std::string& source, const std::string& message) {
    std::vector<Sink> sinks;
    {
        std::lock_guard lock(mutex_);
        ++counts_[level_slot(level)];
        if (level < level_) return;
        for (auto& [_, s] : sinks_) sinks.push_back(s);
    }
    LogRecord rec{level, printable_text(source, true), printable_text(message, true)};  // sinks take text
    if (sinks.empty()) {
        if (level >= LogLevel::Warning) std::fprintf(stderr, "[openflipper:%s] %s\n", rec.source.c_str(), rec.message.c_str());
        return;
    }
    // Called outside the lock so a sink may log again without deadlocking.
    for (auto& s : sinks) s(rec);
}

int Logger::add_sink(Sink sink) {
    std::lock_guard lock(mutex_);
    sinks_.emplace_back(next_id_, std::move(sink));
    return next_id_++;
}

void Logger::remove_sink(int id) {
    std::lock_guard lock(mutex_);
    std::erase_if(sinks_, [id](auto& p) { return p.first == id; });
}

size_t Logger::count(LogLevel at_least) const {
    std::lock_guard lock(mutex_);
    size_t n = 0;
    for (int i = level_slot(at_least); i < 4; ++i) n += counts_[i];
    return n;
}

}  // namespace of

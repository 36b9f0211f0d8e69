#pragma once
// Logger: leveled messages to any number of sinks (stderr, Python's
// logging, the app's log widget). Thread-safe.
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace of {

enum class LogLevel { Debug = 10, Info = 20, Warning = 30, Error = 40 };

struct LogRecord {
    LogLevel level;
    std::string source;   // plug-in or module name
    std::string message;
};

class Logger {
public:
    using Sink = std::function<void(const LogRecord&)>;
    static Logger& instance();

    void log(LogLevel level, const std::string& source, const std::string& message);
    void debug(const std::string& src, const std::string& msg) { log(LogLevel::Debug, src, msg); }
    void info(const std::string& src, const std::string& msg) { log(LogLevel::Info, src, msg); }
    void warning(const std::string& src, const std::string& msg) { log(LogLevel::Warning, src, msg); }
    void error(const std::string& src, const std::string& msg) { log(LogLevel::Error, src, msg); }

    int add_sink(Sink sink);   // returns an id for remove_sink
    void remove_sink(int id);
    // Messages below this level are dropped before reaching any sink.
    void set_level(LogLevel level) { level_ = level; }
    LogLevel level() const { return level_; }
    // When no sink is installed, records go to stderr at Warning and above.
    size_t count(LogLevel at_least) const;  // records logged since start (for smoke tests)

private:
    mutable std::mutex mutex_;
    std::vector<std::pair<int, Sink>> sinks_;
    int next_id_ = 1;
    LogLevel level_ = LogLevel::Info;
    size_t counts_[4] = {0, 0, 0, 0};
};

inline Logger& log() { return Logger::instance(); }

}  // namespace of

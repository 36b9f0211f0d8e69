#include "log_feed.h"

#include <QMetaObject>

#include "openflipper/core/logger.h"

namespace ofapp {

LogFeed& LogFeed::instance() {
    static LogFeed feed;
    return feed;
}

void LogFeed::start() {
    std::lock_guard lock(mutex_);
    if (sink_) return;
    sink_ = of::log().add_sink([this](const of::LogRecord& r) {
        push(int(r.level), QString::fromStdString(r.source), QString::fromStdString(r.message));
    });
}

void LogFeed::push(int level, const QString& source, const QString& message) {
    std::lock_guard lock(mutex_);
    if (receiver_) {
        // Queued even on the GUI thread: the widget never changes inside the call that logged.
        QMetaObject::invokeMethod(receiver_.data(), [deliver = deliver_, level, source, message] { deliver(level, source, message); },
                                  Qt::QueuedConnection);
        return;
    }
    if (backlog_.size() >= kMaxBacklog) backlog_.erase(backlog_.begin());
    backlog_.push_back({level, source, message});
}

void LogFeed::attach(QObject* receiver, Deliver deliver) {
    std::vector<Record> earlier;
    {
        std::lock_guard lock(mutex_);
        earlier.swap(backlog_);
        receiver_ = receiver;
        deliver_ = deliver;
    }
    for (auto& r : earlier) deliver(r.level, r.source, r.message);
}

void LogFeed::detach() {
    std::lock_guard lock(mutex_);
    receiver_ = nullptr;
    deliver_ = nullptr;
}

}  // namespace ofapp

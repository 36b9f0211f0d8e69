#pragma once
// LogFeed: what the log widget shows, kept from before the widget exists.
// The app starts it before plug-ins load (openflipper.app.main), so their
// load errors and warnings wait in a backlog until the window's log widget
// attaches; from then on records reach it queued on the GUI thread, from
// any thread. Two sources feed it: the C++ logger (every of::log() record,
// C++ and Python plug-ins alike) and Python's logging (a handler that
// openflipper.app installs; records the log bridge forwards from C++ are
// not fed twice). One per process.
#include <QObject>
#include <QPointer>
#include <QString>
#include <functional>
#include <mutex>
#include <vector>

namespace ofapp {

class LogFeed {
public:
    using Deliver = std::function<void(int level, const QString& source, const QString& message)>;
    static LogFeed& instance();

    void start();  // installs the C++ logger sink (idempotent)
    void push(int level, const QString& source, const QString& message);  // any thread
    // GUI thread: delivers the backlog now, later records queued to receiver's thread until detach.
    void attach(QObject* receiver, Deliver deliver);
    void detach();

private:
    struct Record {
        int level;
        QString source, message;
    };
    static constexpr size_t kMaxBacklog = 10000;  // the oldest go first
    std::mutex mutex_;
    std::vector<Record> backlog_;
    QPointer<QObject> receiver_;
    Deliver deliver_;
    int sink_ = 0;
};

}  // namespace ofapp

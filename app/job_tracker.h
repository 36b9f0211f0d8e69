#pragma once
// JobTracker: registry functions started from the GUI run as of::Job on a
// worker thread (the window never waits for them); a timer polls their
// progress and reports the end. The call itself is logged to the script
// log by the registry, like any other call.
#include <QObject>
#include <QString>
#include <QTimer>
#include <map>
#include <memory>

#include "openflipper/core/function_registry.h"
#include "openflipper/core/job.h"
#include "openflipper/core/scene.h"

namespace ofapp {

class JobTracker : public QObject {
    Q_OBJECT
public:
    explicit JobTracker(of::Scene& scene, QObject* parent = nullptr);
    ~JobTracker() override;

    // Starts plugin.name(keywords) as a job; returns its id.
    int start(const std::string& plugin, const std::string& name, const of::Args& keywords);
    void cancel(int id);
    void cancel_all();
    size_t running() const { return jobs_.size(); }
    bool wait_all(double timeout_s);  // for shutdown: true once none runs

Q_SIGNALS:
    void progress(int id, double fraction, const QString& stage);
    // state: "finished", "failed" or "cancelled"; message: the result's literal or the error.
    void finished(int id, const QString& state, const QString& message);
    void running_changed(int count);

private:
    void poll();
    of::Scene& scene_;
    std::map<int, std::shared_ptr<of::Job>> jobs_;
    QTimer timer_;
};

}  // namespace ofapp

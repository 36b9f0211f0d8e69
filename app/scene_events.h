#pragma once
// SceneEvents: the scene's events and the logger's records as Qt signals
// on the GUI thread. Jobs change the scene and log from worker threads;
// everything arrives here queued, so widgets only ever run on the GUI thread.
#include <QObject>
#include <QString>

#include "openflipper/core/scene.h"

namespace ofapp {

class SceneEvents : public QObject {
    Q_OBJECT
public:
    explicit SceneEvents(of::Scene& scene, QObject* parent = nullptr);
    ~SceneEvents() override;

Q_SIGNALS:
    void objects_changed();                    // added, removed, renamed, shown/hidden, regrouped
    void object_updated(int id, unsigned type);  // every ObjectUpdated (UpdateType bits)
    void script_command(const QString& line);  // a line appended to the script log
    void log_record(int level, const QString& source, const QString& message);

private:
    of::Scene& scene_;
    std::vector<int> subscriptions_;
    int sink_ = 0;
};

}  // namespace ofapp

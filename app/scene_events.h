#pragma once
// SceneEvents: the scene's events, its recorder's commands and plug-in
// (re)loads as Qt signals on the GUI thread (log records: log_feed.h). Jobs
// change the scene and log from worker threads; everything arrives here
// queued, so widgets only ever run on the GUI thread. The widgets refresh
// from these signals alone (nothing polls).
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
    void objects_changed();                    // added, removed, renamed, shown/hidden, target/source, regrouped
    void object_updated(int id, unsigned type);  // every ObjectUpdated (UpdateType bits)
    void command_recorded(qulonglong seq, const QString& summary);  // a command of the recorder (arrays summarized)
    void plugins_changed();                    // plug-ins loaded, reloaded or unloaded (the function registry changed)

private:
    of::Scene& scene_;
    std::vector<int> subscriptions_;
    int registry_listener_ = 0;
};

}  // namespace ofapp

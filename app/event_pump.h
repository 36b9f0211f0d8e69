#pragma once
// EventPump: delivers the scene's queued events (EventBus::post from device
// threads, jobs, network) on the GUI thread as soon as they are posted: the
// bus's post notifier schedules one drain at a time on the event loop, so
// subscribers (device mappings, plug-ins) run there, never on the posting thread.
#include <QObject>
#include <memory>

#include "openflipper/core/scene.h"

namespace ofapp {

class EventPump : public QObject {
    Q_OBJECT
public:
    explicit EventPump(of::Scene& scene, QObject* parent = nullptr);
    ~EventPump() override;

private:
    struct Shared;  // what the posting threads reach: the pump (until it goes) and the scheduled flag
    void drain();

    of::Scene& scene_;
    std::shared_ptr<Shared> shared_;
};

}  // namespace ofapp

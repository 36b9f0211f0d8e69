#include "event_pump.h"

#include <QMetaObject>
#include <mutex>

#include "openflipper/core/event_bus.h"
#include "python_env.h"

namespace ofapp {

struct EventPump::Shared {
    std::mutex mutex;
    EventPump* pump = nullptr;  // null once the pump is destroyed
    bool scheduled = false;
};

EventPump::EventPump(of::Scene& scene, QObject* parent) : QObject(parent), scene_(scene), shared_(std::make_shared<Shared>()) {
    shared_->pump = this;
    scene_.events().set_post_notifier([shared = shared_] {
        std::lock_guard lock(shared->mutex);
        if (!shared->pump || shared->scheduled) return;
        shared->scheduled = true;
        QMetaObject::invokeMethod(shared->pump, [pump = shared->pump] { pump->drain(); }, Qt::QueuedConnection);
    });
    drain();  // what was posted before the window existed
}

EventPump::~EventPump() {
    scene_.events().set_post_notifier({});
    std::lock_guard lock(shared_->mutex);  // waits for a notifier that is running now
    shared_->pump = nullptr;
}

void EventPump::drain() {
    {
        std::lock_guard lock(shared_->mutex);
        shared_->scheduled = false;  // before draining: a post during the drain schedules the next one
    }
    scene_.events().process_events();
    python_ran();  // subscribers (device mappings, plug-ins) may have moved a camera
}

}  // namespace ofapp

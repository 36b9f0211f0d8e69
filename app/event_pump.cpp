#include "event_pump.h"

#include <QMetaObject>

#include "openflipper/core/event_bus.h"

namespace ofapp {

EventPump::EventPump(of::Scene& scene, QObject* parent) : QObject(parent), scene_(scene) {
    scene_.events().set_post_notifier([this] {
        if (!scheduled_.exchange(true)) QMetaObject::invokeMethod(this, &EventPump::drain, Qt::QueuedConnection);
    });
    drain();  // what was posted before the window existed
}

EventPump::~EventPump() { scene_.events().set_post_notifier({}); }

void EventPump::drain() {
    scheduled_ = false;  // before draining: a post during the drain schedules the next one
    scene_.events().process_events();
}

}  // namespace ofapp

#include "scene_events.h"

#include <QMetaObject>

#include "openflipper/core/event_bus.h"
#include "openflipper/core/logger.h"

namespace ofapp {

SceneEvents::SceneEvents(of::Scene& scene, QObject* parent) : QObject(parent), scene_(scene) {
    auto& bus = scene.events();
    // Queued even on the GUI thread: handlers then never run inside a scene call.
    auto later = [this](auto fn) { QMetaObject::invokeMethod(this, fn, Qt::QueuedConnection); };
    subscriptions_.push_back(bus.subscribe<of::ObjectAdded>([this, later](const of::ObjectAdded&) {
        later([this] { Q_EMIT objects_changed(); });
    }));
    subscriptions_.push_back(bus.subscribe<of::ObjectRemoved>([this, later](const of::ObjectRemoved&) {
        later([this] { Q_EMIT objects_changed(); });
    }));
    subscriptions_.push_back(bus.subscribe<of::ObjectUpdated>([this, later](const of::ObjectUpdated& e) {
        int id = e.id;
        auto type = unsigned(e.type);
        later([this, id, type] {
            Q_EMIT object_updated(id, type);
            if (of::touches(of::UpdateType(type), of::UpdateType::Name | of::UpdateType::Visibility | of::UpdateType::Topology))
                Q_EMIT objects_changed();
        });
    }));
    subscriptions_.push_back(bus.subscribe<of::ScriptCommand>([this, later](const of::ScriptCommand& e) {
        QString line = QString::fromStdString(e.line);
        later([this, line] { Q_EMIT script_command(line); });
    }));
    sink_ = of::log().add_sink([this, later](const of::LogRecord& r) {
        int level = int(r.level);
        QString src = QString::fromStdString(r.source), msg = QString::fromStdString(r.message);
        later([this, level, src, msg] { Q_EMIT log_record(level, src, msg); });
    });
}

SceneEvents::~SceneEvents() {
    of::log().remove_sink(sink_);
    for (int id : subscriptions_) scene_.events().unsubscribe(id);
}

}  // namespace ofapp

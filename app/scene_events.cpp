#include "scene_events.h"

#include <QMetaObject>

#include "openflipper/core/command_script.h"
#include "openflipper/core/event_bus.h"
#include "openflipper/core/function_registry.h"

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
            if (of::touches(of::UpdateType(type), of::UpdateType::Name | of::UpdateType::Visibility | of::UpdateType::Topology |
                                                      of::UpdateType::Flags | of::UpdateType::Parent))
                Q_EMIT objects_changed();
        });
    }));
    subscriptions_.push_back(bus.subscribe<of::CommandRecorded>([this, later](const of::CommandRecorded& e) {
        qulonglong seq = e.command->seq;
        QString summary = QString::fromStdString(of::script_line(*e.command, true));
        later([this, seq, summary] { Q_EMIT command_recorded(seq, summary); });
    }));
    registry_listener_ = of::FunctionRegistry::instance().add_listener([this, later] { later([this] { Q_EMIT plugins_changed(); }); });
}

SceneEvents::~SceneEvents() {
    of::FunctionRegistry::instance().remove_listener(registry_listener_);
    for (int id : subscriptions_) scene_.events().unsubscribe(id);
}

}  // namespace ofapp

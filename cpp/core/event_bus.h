#pragma once
// EventBus: typed events, dispatched synchronously (publish) or queued
// (post, thread-safe, drained by process_events() from the owning thread:
// the app's event loop or a script). C++ and Python subscribers alike.
#include <any>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/core/logger.h"

namespace of {

// The framework's own event types; each names itself for Python subscribers.
struct ObjectAdded {
    static constexpr const char* kName = "ObjectAdded";
    ObjectId id;
};
struct ObjectRemoved {
    static constexpr const char* kName = "ObjectRemoved";
    ObjectId id;
};
struct ObjectUpdated {
    static constexpr const char* kName = "ObjectUpdated";
    ObjectId id;
    UpdateType type;
};
struct JobProgressEvent {
    static constexpr const char* kName = "JobProgress";
    int job_id;
    double fraction;
    std::string stage;
};
// An event defined outside C++ (a Python plug-in's own type).
struct CustomEvent {
    std::string name;
    std::any payload;
};

class EventBus {
public:
    using SubscriptionId = int;
    using RawHandler = std::function<void(const std::string& name, const std::any& event)>;

    template <class E>
    SubscriptionId subscribe(std::function<void(const E&)> fn) {
        return subscribe_raw(E::kName, [fn = std::move(fn)](const std::string&, const std::any& a) {
            fn(std::any_cast<const E&>(a));
        });
    }
    // Subscribes by event name; "*" receives every event.
    SubscriptionId subscribe_raw(const std::string& name, RawHandler fn);
    void unsubscribe(SubscriptionId id);

    template <class E>
    void publish(const E& e) {
        dispatch(E::kName, std::any(e));
    }
    template <class E>
    void post(E e) {
        enqueue(E::kName, std::any(std::move(e)));
    }
    void publish_custom(const std::string& name, std::any payload) { dispatch(name, payload); }
    void post_custom(const std::string& name, std::any payload) { enqueue(name, std::move(payload)); }

    // Dispatches queued events in posting order; returns how many.
    size_t process_events();
    size_t pending() const;
    // Called on the posting thread after each post (outside the lock), so an
    // event loop can wake and drain the queue at once; empty to stop. The app sets it.
    void set_post_notifier(std::function<void()> fn);

private:
    void dispatch(const std::string& name, const std::any& event);
    void enqueue(std::string name, std::any event);

    mutable std::mutex mutex_;
    std::vector<std::pair<SubscriptionId, std::pair<std::string, RawHandler>>> handlers_;
    std::vector<std::pair<std::string, std::any>> queue_;
    std::function<void()> notifier_;
    SubscriptionId next_id_ = 1;
};

}  // namespace of

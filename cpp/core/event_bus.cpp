#include "openflipper/core/event_bus.h"

#include <exception>

namespace of {

EventBus::SubscriptionId EventBus::subscribe_raw(const std::string& name, RawHandler fn) {
    std::lock_guard lock(mutex_);
    handlers_.push_back({next_id_, {name, std::move(fn)}});
    return next_id_++;
}

void EventBus::unsubscribe(SubscriptionId id) {
    std::lock_guard lock(mutex_);
    std::erase_if(handlers_, [id](auto& h) { return h.first == id; });
}

void EventBus::dispatch(const std::string& name, const std::any& event) {
    std::vector<RawHandler> targets;
    {
        std::lock_guard lock(mutex_);
        for (auto& [_, h] : handlers_)
            if (h.first == name || h.first == "*") targets.push_back(h.second);
    }
    // Handlers run outside the lock (they may subscribe or publish); one
    // failing handler is logged and does not stop the others.
    for (auto& h : targets) {
        try {
            h(name, event);
        } catch (const std::exception& e) {
            log().error("events", "handler for " + name + " failed: " + e.what());
        }
    }
}

void EventBus::enqueue(std::string name, std::any event) {
    std::function<void()> notify;
    {
        std::lock_guard lock(mutex_);
        queue_.emplace_back(std::move(name), std::move(event));
        notify = notifier_;
    }
    if (notify) notify();
}

void EventBus::set_post_notifier(std::function<void()> fn) {
    std::lock_guard lock(mutex_);
    notifier_ = std::move(fn);
}

size_t EventBus::process_events() {
    std::vector<std::pair<std::string, std::any>> batch;
    {
        std::lock_guard lock(mutex_);
        batch.swap(queue_);
    }
    for (auto& [name, e] : batch) dispatch(name, e);
    return batch.size();
}

size_t EventBus::pending() const {
    std::lock_guard lock(mutex_);
    return queue_.size();
}

}  // namespace of

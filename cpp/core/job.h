#pragma once
// Job: runs a function on a worker thread with progress (0..1), stage
// text, cooperative cancel and a result or exception. Progress reports are
// posted to an event bus as JobProgressEvent (queued; thread-safe), so the
// app's event loop or a script's process_events() sees them.
// Lifecycle: Job::start -> (progress, cancel) -> wait -> result().
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "openflipper/core/progress.h"
#include "openflipper/core/value.h"

namespace of {

class EventBus;

class Job : public Progress, public std::enable_shared_from_this<Job> {
public:
    enum class State { Running, Finished, Failed, Cancelled };
    using Fn = std::function<Value(Progress&)>;

    // Starts fn on a new (detached) thread; the thread keeps the job alive.
    // bus may be null; it must outlive the job when given. Throws
    // PluginError once shutdown() began.
    static std::shared_ptr<Job> start(Fn fn, EventBus* bus = nullptr, std::string name = {});

    // The process is ending (interpreter exit, app quit): refuses new jobs,
    // cancels the running ones and waits up to timeout_s seconds for them
    // to end (they stop at their next cancel check). Returns how many still
    // run. Jobs must not outlive what they use (registries, the interpreter).
    static size_t shutdown(double timeout_s);
    static size_t running_count();

    int id() const { return id_; }
    const std::string& name() const { return name_; }

    // Progress interface (called by the worker).
    void report(double fraction, const std::string& stage = {}) override;
    bool cancel_requested() const override { return cancel_.load(); }

    // The function stops at its next check, or where the cancel hook makes it stop.
    void cancel();
    // Called by cancel() on the cancelling thread while set (a Python
    // function's job raises Cancelled in the job's thread through it).
    void set_cancel_hook(std::function<void()> hook);
    double progress() const;            // last reported fraction in 0..1
    std::string stage() const;
    State state() const;
    bool done() const { return state() != State::Running; }

    // Waits up to timeout_s seconds (negative: forever); true once done.
    bool wait(double timeout_s = -1) const;
    // Waits, then returns the value or rethrows the function's exception (Cancelled when cancelled).
    Value result() const;

private:
    Job(Fn fn, EventBus* bus, std::string name);
    void run();

    static std::atomic<int> next_id_;
    int id_;
    std::string name_;
    Fn fn_;
    EventBus* bus_;
    std::atomic<bool> cancel_{false};
    std::function<void()> cancel_hook_;  // mutex_
    mutable std::mutex mutex_;
    mutable std::condition_variable cv_;
    double fraction_ = 0;
    double posted_fraction_ = -1;
    std::string stage_;
    State state_ = State::Running;
    Value value_;
    std::exception_ptr error_;
};

// Reports a sub-range [lo, hi] of a parent progress as 0..1 (for functions
// made of several phases).
class SubProgress : public Progress {
public:
    SubProgress(Progress& parent, double lo, double hi) : parent_(parent), lo_(lo), hi_(hi) {}
    void report(double f, const std::string& stage = {}) override { parent_.report(lo_ + (hi_ - lo_) * f, stage); }
    bool cancel_requested() const override { return parent_.cancel_requested(); }

private:
    Progress& parent_;
    double lo_, hi_;
};

}  // namespace of

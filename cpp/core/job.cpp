#include "openflipper/core/job.h"

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include <cxxabi.h>

#include "openflipper/core/errors.h"
#include "openflipper/core/event_bus.h"

namespace of {

std::atomic<int> Job::next_id_{1};

Job::Job(Fn fn, EventBus* bus, std::string name) : id_(next_id_++), name_(std::move(name)), fn_(std::move(fn)), bus_(bus) {}

namespace {

// The jobs started and not yet ended, for shutdown().
struct RunningJobs {
    std::mutex mutex;
    std::condition_variable ended;
    std::vector<std::weak_ptr<Job>> jobs;
    size_t running = 0;
    bool shutting_down = false;
};

RunningJobs& running_jobs() {
    static auto* r = new RunningJobs;  // leaked: a detached thread may end after static destructors ran
    return *r;
}

}  // namespace

std::shared_ptr<Job> Job::start(Fn fn, EventBus* bus, std::string name) {
    std::shared_ptr<Job> job(new Job(std::move(fn), bus, std::move(name)));
    RunningJobs& r = running_jobs();
    {
        std::lock_guard lock(r.mutex);
        if (r.shutting_down) throw PluginError("job '" + job->name_ + "' not started: the process is shutting down");
        std::erase_if(r.jobs, [](const std::weak_ptr<Job>& w) { return w.expired(); });
        r.jobs.push_back(job);
        ++r.running;
    }
    try {
        std::thread([job] { job->run(); }).detach();
    } catch (...) {  // no thread (a resource limit): the caller gets the error, nothing runs
        std::lock_guard lock(r.mutex);
        --r.running;
        throw;
    }
    return job;
}

void Job::cancel() {
    cancel_ = true;
    std::function<void()> hook;
    {
        std::lock_guard lock(mutex_);
        hook = cancel_hook_;
    }
    if (hook) hook();
}

void Job::set_cancel_hook(std::function<void()> hook) {
    std::lock_guard lock(mutex_);
    cancel_hook_ = std::move(hook);
}

size_t Job::shutdown(double timeout_s) {
    RunningJobs& r = running_jobs();
    std::vector<std::shared_ptr<Job>> jobs;
    {
        std::lock_guard lock(r.mutex);
        r.shutting_down = true;
        for (auto& w : r.jobs)
            if (auto j = w.lock()) jobs.push_back(std::move(j));
    }
    for (auto& j : jobs) j->cancel();
    std::unique_lock lock(r.mutex);
    r.ended.wait_for(lock, std::chrono::duration<double>(std::max(0.0, timeout_s)), [&] { return r.running == 0; });
    return r.running;
}

size_t Job::running_count() {
    RunningJobs& r = running_jobs();
    std::lock_guard lock(r.mutex);
    return r.running;
}

void Job::run() {
    struct Ended {  // counted however the thread leaves run()
        ~Ended() {
            RunningJobs& r = running_jobs();
            std::lock_guard lock(r.mutex);
            --r.running;
            r.ended.notify_all();
        }
    } ended;
    Value v;
    std::exception_ptr err;
    State final_state = State::Finished;
    try {
        v = fn_(*this);
    } catch (abi::__forced_unwind&) {  // the thread is being ended (pthread_exit at interpreter exit): let it unwind
        throw;
    } catch (const Cancelled&) {
        err = std::current_exception();
        final_state = State::Cancelled;
    } catch (...) {
        err = std::current_exception();
        final_state = State::Failed;
    }
    {
        std::lock_guard lock(mutex_);
        if (final_state == State::Finished) fraction_ = 1.0;
        value_ = std::move(v);
        error_ = err;
        state_ = final_state;
    }
    if (bus_) bus_->post(JobProgressEvent{id_, final_state == State::Finished ? 1.0 : progress(),
                                          final_state == State::Finished    ? "done"
                                          : final_state == State::Cancelled ? "cancelled"
                                                                             : "failed"});
    set_cancel_hook(nullptr);
    fn_ = nullptr;  // release what the function captured (the scene, for a binding) after the last post
    cv_.notify_all();
}

void Job::report(double fraction, const std::string& stage) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    bool post = false;
    double f = 0;
    std::string st;
    {
        std::lock_guard lock(mutex_);
        fraction_ = std::max(fraction_, fraction);
        bool new_stage = !stage.empty() && stage != stage_;
        if (!stage.empty()) stage_ = stage;
        // Post at most every percent (or on a new stage), so the queue stays short.
        if (new_stage || fraction_ - posted_fraction_ >= 0.01) {
            posted_fraction_ = fraction_;
            post = true;
        }
        f = fraction_;
        st = stage_;
    }
    if (post && bus_) bus_->post(JobProgressEvent{id_, f, st});
}

double Job::progress() const {
    std::lock_guard lock(mutex_);
    return fraction_;
}

std::string Job::stage() const {
    std::lock_guard lock(mutex_);
    return stage_;
}

Job::State Job::state() const {
    std::lock_guard lock(mutex_);
    return state_;
}

bool Job::wait(double timeout_s) const {
    std::unique_lock lock(mutex_);
    auto finished = [this] { return state_ != State::Running; };
    if (timeout_s < 0) {
        cv_.wait(lock, finished);
        return true;
    }
    return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), finished);
}

Value Job::result() const {
    wait();
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
    return value_;
}

}  // namespace of

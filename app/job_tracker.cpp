#include "job_tracker.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"

namespace ofapp {

JobTracker::JobTracker(of::Scene& scene, QObject* parent) : QObject(parent), scene_(scene) {
    connect(&timer_, &QTimer::timeout, this, &JobTracker::poll);
    timer_.setInterval(30);
}

JobTracker::~JobTracker() {
    cancel_all();
    wait_all(30);
}

int JobTracker::start(const std::string& plugin, const std::string& name, const of::Args& keywords) {
    of::FunctionRegistry::instance().get(plugin, name);  // unknown names fail here, not on the worker
    of::Scene* scene = &scene_;
    auto job = of::Job::start(
        [scene, plugin, name, keywords](of::Progress& p) {
            return of::FunctionRegistry::instance().call(*scene, plugin, name, {}, keywords, &p);
        },
        nullptr, plugin + "." + name);
    jobs_[job->id()] = job;
    if (!timer_.isActive()) timer_.start();
    Q_EMIT running_changed(int(jobs_.size()));
    return job->id();
}

void JobTracker::cancel(int id) {
    auto it = jobs_.find(id);
    if (it != jobs_.end()) it->second->cancel();
}

void JobTracker::cancel_all() {
    for (auto& [id, job] : jobs_) job->cancel();
}

bool JobTracker::wait_all(double timeout_s) {
    for (auto& [id, job] : jobs_)
        if (!job->wait(timeout_s)) return false;
    poll();
    return jobs_.empty();
}

void JobTracker::poll() {
    for (auto it = jobs_.begin(); it != jobs_.end();) {
        auto job = it->second;
        int id = it->first;
        if (!job->done()) {
            Q_EMIT progress(id, job->progress(), QString::fromStdString(job->stage()));
            ++it;
            continue;
        }
        it = jobs_.erase(it);
        QString state = "finished", message;
        try {
            message = QString::fromStdString(of::python_literal(job->result()));
            of::log().info("jobs", job->name() + " finished: " + message.toStdString());
        } catch (const of::Cancelled&) {
            state = "cancelled";
            message = "cancelled";
            of::log().warning("jobs", job->name() + " cancelled; the object is unchanged");
        } catch (const std::exception& e) {
            state = "failed";
            message = e.what();
            of::log().error("jobs", job->name() + " failed: " + e.what());
        }
        Q_EMIT finished(id, state, message);
        Q_EMIT running_changed(int(jobs_.size()));
    }
    if (jobs_.empty()) timer_.stop();
}

}  // namespace ofapp

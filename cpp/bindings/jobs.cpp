// Bindings of jobs, progress and undo/redo: _core._Job (a running registry
// call) and the _Scene methods behind scene.undo/redo and background jobs.
#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/call_values.h"
#include "openflipper/core/backup.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/job.h"
#include "openflipper/core/logger.h"
#include "openflipper/core/scene.h"

namespace of::py_bind {

namespace {

// A job plus the scene it runs on (kept alive while the handle lives).
struct JobHandle {
    std::shared_ptr<Job> job;
    std::shared_ptr<Scene> scene;
};

const char* state_name(Job::State s) {
    switch (s) {
        case Job::State::Running: return "running";
        case Job::State::Finished: return "finished";
        case Job::State::Failed: return "failed";
        case Job::State::Cancelled: return "cancelled";
    }
    return "?";
}

DataObject& object_of(Scene& s, const py::handle& obj) {
    if (py::isinstance<DataObject>(obj)) {
        DataObject& o = alive(obj.cast<DataObject&>());
        if (o.scene() != &s) throw InvalidInput("object " + std::to_string(o.id()) + " is not in this scene");
        return o;
    }
    return s.object(obj.cast<ObjectId>());
}

}  // namespace

void bind_jobs(py::module_& m) {
    m.def(
        "_shutdown_jobs",
        [](double warn_every_s) {
            py::gil_scoped_release nogil;  // Python functions' jobs need the GIL to end
            while (size_t left = Job::shutdown(warn_every_s))
                Logger::instance().warning("jobs", "exiting: waiting for " + std::to_string(left) +
                                                       " cancelled background job(s) to stop");
        },
        py::arg("warn_every_s") = 5.0,
        "At interpreter exit: refuses new jobs, cancels the running ones and waits until they have ended.");
    m.def("_running_jobs", &Job::running_count, "How many background jobs run now.");
    py::class_<JobHandle>(m, "_Job", "A registry call running on a worker thread; use openflipper.jobs.Job.")
        .def_property_readonly("id", [](JobHandle& h) { return h.job->id(); })
        .def_property_readonly("name", [](JobHandle& h) { return h.job->name(); })
        .def_property_readonly("progress", [](JobHandle& h) { return h.job->progress(); }, "Fraction done, 0..1.")
        .def_property_readonly("stage", [](JobHandle& h) { return h.job->stage(); }, "What the job is doing now.")
        .def_property_readonly("state", [](JobHandle& h) { return std::string(state_name(h.job->state())); },
                               "'running', 'finished', 'failed' or 'cancelled'.")
        .def_property_readonly("done", [](JobHandle& h) { return h.job->done(); })
        .def("cancel", [](JobHandle& h) { h.job->cancel(); }, "Asks the job to stop; the object stays as it was.")
        .def(
            "wait",
            [](JobHandle& h, double timeout) {
                py::gil_scoped_release nogil;
                return h.job->wait(timeout);
            },
            py::arg("timeout") = -1.0, "Waits up to timeout seconds (negative: forever); True once done.")
        .def(
            "result",
            [](JobHandle& h) {
                Value v;
                {
                    py::gil_scoped_release nogil;
                    v = h.job->result();
                }
                return from_value(v, h.scene.get());
            },
            "Waits and returns the function's value, or raises its exception (Cancelled when cancelled).");

    auto scene = py::reinterpret_borrow<py::class_<Scene, std::shared_ptr<Scene>>>(m.attr("_Scene"));
    scene
        .def(
            "_start_job",
            [](py::object self, const std::string& plugin, const std::string& name, py::args args, py::kwargs kwargs) {
                auto s = self.cast<std::shared_ptr<Scene>>();
                std::vector<Value> positional = positional_values(plugin + "." + name, args);
                Args keywords = keyword_values(plugin + "." + name, kwargs);
                FunctionRegistry::instance().get(plugin, name);  // unknown names raise here, not in the job
                Scene* raw = s.get();
                auto job = Job::start(
                    [s, plugin, name, positional, keywords](Progress& p) {
                        return FunctionRegistry::instance().call(*s, plugin, name, positional, keywords, &p);
                    },
                    &raw->events(), plugin + "." + name);
                return JobHandle{job, s};
            },
            "Starts a registry call on a worker thread; returns a _Job.")
        .def(
            "_undo",
            [](Scene& s, py::handle obj) {
                ObjectId id = object_of(s, obj).id();
                py::gil_scoped_release nogil;
                s.undo(id);
            },
            py::arg("obj"))
        .def(
            "_redo",
            [](Scene& s, py::handle obj) {
                ObjectId id = object_of(s, obj).id();
                py::gil_scoped_release nogil;
                s.redo(id);
            },
            py::arg("obj"))
        .def(
            "backup",
            [](Scene& s, py::handle obj, const std::string& description) {
                ObjectId id = object_of(s, obj).id();
                py::gil_scoped_release nogil;
                s.backup(id, description);
            },
            py::arg("obj"), py::arg("description") = "change",
            "Records obj's current state (a copy) so that scene.undo(obj) returns to it; recorded, so a replay can undo too.")
        .def(
            "_begin_change",
            [](Scene& s, py::handle obj, const std::string& description) {
                DataObject& o = object_of(s, obj);
                py::gil_scoped_release nogil;
                s.backups().begin_change(o, description);
            },
            py::arg("obj"), py::arg("description"), "Records obj's state before a change (keeps the redo history).")
        .def("_commit_change", [](Scene& s, py::handle obj) { s.backups().commit_change(object_of(s, obj).id()); },
             py::arg("obj"), "The change begun is made: drops obj's redo history.")
        .def(
            "_revert_change",
            [](Scene& s, py::handle obj) {
                DataObject& o = object_of(s, obj);
                py::gil_scoped_release nogil;
                s.backups().revert_change(o);
            },
            py::arg("obj"), "The change begun failed: restores obj and forgets the step.")
        .def("undo_count", [](Scene& s, py::handle obj) { return s.backups().undo_count(object_of(s, obj).id()); },
             py::arg("obj"), "How many steps scene.undo(obj) can go back.")
        .def("redo_count", [](Scene& s, py::handle obj) { return s.backups().redo_count(object_of(s, obj).id()); },
             py::arg("obj"), "How many undone steps scene.redo(obj) can re-apply.")
        .def("undo_description",
             [](Scene& s, py::handle obj) { return s.backups().undo_description(object_of(s, obj).id()); },
             py::arg("obj"), "What the next undo reverts ('decimater.decimate'...), or ''.")
        .def("set_undo_limits", [](Scene& s, size_t max_bytes, size_t max_steps) { s.backups().set_limits(max_bytes, max_steps); },
             py::arg("max_bytes"), py::arg("max_steps"),
             "Bounds the undo history: total bytes over all objects, and steps per object.")
        .def("undo_memory", [](Scene& s) { return s.backups().bytes(); }, "Bytes held by the undo history.");
}

}  // namespace of::py_bind

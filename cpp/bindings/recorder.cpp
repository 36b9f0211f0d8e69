// Bindings of the recorder: Command, the scene's command stream and script
// log, replay (commands, their JSON), and the array codec behind of.array.
#include <memory>
#include <thread>

#include "openflipper/bindings/bindings.h"
#include "openflipper/core/array_codec.h"
#include "openflipper/core/command_script.h"
#include "openflipper/core/object_properties.h"
#include "openflipper/core/recorder.h"
#include "openflipper/core/replay.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/type_registry.h"

namespace of::py_bind {

namespace {

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }
std::string json_dumps(const py::handle& obj) { return py::module_::import("json").attr("dumps")(obj).cast<std::string>(); }

// A command given as a Command, its JSON-safe dict, or its JSON text.
Command command_of(const py::handle& h) {
    if (py::isinstance<Command>(h)) return h.cast<const Command&>();
    if (py::isinstance<py::str>(h)) return command_from_json_text(h.cast<std::string>());
    if (py::isinstance<py::dict>(h)) return command_from_json_text(json_dumps(h));
    throw py::type_error("a command is an openflipper Command, its JSON dict or its JSON text, got " +
                         std::string(py::str(py::type::handle_of(h).attr("__name__"))));
}

py::dict params_dict(const Args& a) {
    py::dict d;
    for (auto& [k, v] : a) d[py::str(k)] = from_value(v, nullptr);
    return d;
}

// `with scene._unrecorded():` a Scope that records nothing, so the changes inside it record nothing
// either (Recorder::Scope is per thread: entered and left on one thread).
class UnrecordedScope {
public:
    explicit UnrecordedScope(std::shared_ptr<Scene> s) : scene_(std::move(s)) {}
    void enter() {
        if (scope_) throw InvalidInput("scene._unrecorded(): already entered");
        scope_ = std::make_unique<Recorder::Scope>(scene_->recorder());
        thread_ = std::this_thread::get_id();
    }
    void exit() {
        if (!scope_) return;
        if (thread_ != std::this_thread::get_id()) throw InvalidInput("scene._unrecorded(): left on another thread than it was entered");
        scope_.reset();
    }

private:
    std::shared_ptr<Scene> scene_;
    std::unique_ptr<Recorder::Scope> scope_;
    std::thread::id thread_;
};

}  // namespace

void bind_recorder(py::module_& m) {
    register_core_types();
    py::class_<Command, std::shared_ptr<Command>>(m, "Command",
                                                 "One recorded scene-changing call: op, typed parameters, sequence number.")
        .def_property_readonly("seq", [](const Command& c) { return c.seq; }, "1, 2, ... in the recording scene.")
        .def_property_readonly("op", [](const Command& c) { return c.op; },
                               "load, add, remove, clear, set_parent, set, set_array, write, update, undo, redo, backup or call.")
        .def_property_readonly("params", [](const Command& c) { return params_dict(c.params); },
                               "The op's parameters (objects as their ids in the recording scene; arrays read-only).")
        .def_property_readonly("args", [](const Command& c) { return params_dict(c.args); }, "A call's arguments.")
        .def_property_readonly("created", [](const Command& c) { return c.created; }, "Ids of the objects it added.")
        .def_property_readonly("label", &Command::label, "A short description ('decimater.decimate', 'set name', ...).")
        .def_property_readonly("nbytes", &Command::bytes, "Approximate bytes it holds.")
        .def("to_json", [](const Command& c) { return json_loads(command_to_json_text(c)); },
             "The command as JSON-safe Python data (exact: doubles bit for bit, arrays encoded).")
        .def("to_json_text", [](const Command& c) { return command_to_json_text(c); }, "The command as JSON text.")
        .def_static("from_json", [](const py::object& j) { return std::make_shared<Command>(command_of(j)); }, py::arg("json"),
                    "Reads a command from its JSON dict or text (checked; ValueError naming what is wrong).")
        .def("line", [](const Command& c) { return script_line(c); }, "The command's script-log line.")
        .def("__repr__", [](const Command& c) { return "<Command " + std::to_string(c.seq) + ": " + c.label() + ">"; });

    py::class_<Replayer>(m, "_Replayer", "Runs recorded commands on a scene; use Scene.replay.")
        .def(py::init([](std::shared_ptr<Scene> s) { return new Replayer(*s); }), py::arg("scene"), py::keep_alive<1, 2>())
        .def(
            "run",
            [](Replayer& r, const py::handle& command) {
                Command c = command_of(command);
                py::gil_scoped_release nogil;
                r.run(c);
            },
            py::arg("command"))
        .def("bind", &Replayer::bind, py::arg("recorded"), py::arg("local"),
             "Lets the commands name `local`, an object of this scene, as `recorded`.")
        .def_property_readonly("mapping", &Replayer::mapping, "{recorded id: this scene's id} of the objects the replay created.");

    py::class_<UnrecordedScope>(m, "_UnrecordedScope", "Changes made inside it are not recorded; use Scene._unrecorded().")
        .def("__enter__", [](UnrecordedScope& u) { u.enter(); })
        .def("__exit__", [](UnrecordedScope& u, const py::args&) { u.exit(); });

    auto scene = py::reinterpret_borrow<py::class_<Scene, std::shared_ptr<Scene>>>(m.attr("_Scene"));
    scene
        .def(
            "commands",
            [](Scene& s) {
                s.recorder().flush_writes();  // what was written through views since the last command is part of the log
                py::list out;
                for (auto& c : s.recorder().commands()) out.append(py::cast(std::const_pointer_cast<Command>(c)));
                return out;
            },
            "Every recorded command, in order (typed, numbered); writes through numpy views not yet recorded are recorded first.")
        .def(
            "script_log",
            [](Scene& s) {
                std::vector<std::string> lines;
                {
                    py::gil_scoped_release nogil;
                    s.recorder().flush_writes();
                    for (auto& c : s.recorder().commands()) lines.push_back(script_line(*c));
                }
                return lines;
            },
            "The commands as readable Python, one line each (scene.replay reads them back; it never runs them).")
        .def("clear_script_log", [](Scene& s) { s.recorder().clear(); }, "Forgets every recorded command (sequence numbers go on).")
        .def("set_log_memory_limit", [](Scene& s, size_t bytes) { s.recorder().set_memory_limit(bytes); }, py::arg("bytes"),
             "Bytes of commands kept in memory; older ones go to a spill file (default 256 MiB).")
        .def("log_memory",
             [](Scene& s) {
                 py::dict d;
                 auto& r = s.recorder();
                 d["commands"] = r.size();
                 d["bytes_in_memory"] = r.memory();
                 d["limit"] = r.memory_limit();
                 d["spilled"] = r.spilled();
                 d["spill_path"] = r.spill_path();
                 return d;
             },
             "The recorder's memory: commands, bytes in memory, limit, commands spilled and the spill file.")
        .def("_set_property",
             [](Scene& s, ObjectId id, const std::string& name, const py::object& v) { s.set_property(id, name, to_value(v)); })
        .def("_unrecorded", [](std::shared_ptr<Scene> s) { return UnrecordedScope(std::move(s)); },
             "A context in which this thread's changes to the scene are not recorded (the caller records their result).")
        .def("_flush_writes", [](Scene& s) { s.recorder().flush_writes(); },
             "Records what was written through numpy views since the last command.");

    m.def("decode_array_json", [](const py::object& j) { return from_array(decode_array_text(py::isinstance<py::str>(j) ? j.cast<std::string>() : json_dumps(j))).attr("copy")(); },
          py::arg("encoded"), "The array an encoded array ({dtype, shape, encoding, data}) stands for (a new, writable copy).");
    m.def("encode_array_json", [](const py::array& a) { return json_loads(encode_array_text(to_array(a))); }, py::arg("array"),
          "An array as JSON-safe {dtype, shape, encoding, data} (exact).");
    m.def(
        "decode_object",
        [](const std::string& type, const py::dict& arrays, const py::dict& attributes) {
            EncodedObject e;
            e.type = type;
            for (auto [k, v] : arrays) e.arrays[py::str(k)] = to_array(py::module_::import("numpy").attr("asarray")(v));
            Value attrs = to_value(attributes);
            e.attributes = std::get<ValueDict>(attrs);
            auto hooks = TypeRegistry::instance().get(type).hooks;
            if (!hooks.decode) throw InvalidInput("objects of type " + type + " cannot be rebuilt (the type has no decode hook)");
            return std::shared_ptr<DataObject>(hooks.decode(e));
        },
        py::arg("type"), py::arg("arrays"), py::arg("attributes"), "Builds an object (not in a scene) from its encoded data.");
    m.def("object_property_names", &object_property_names, "The properties every object has (recorded as 'set' commands).");
    m.def("is_python_identifier", &is_python_identifier);
}

}  // namespace of::py_bind

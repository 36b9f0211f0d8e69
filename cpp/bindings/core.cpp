// Bindings of cpp/core: errors, UpdateType, DataObject, Group, Scene,
// function registry, logger bridge, events.
#include <pybind11/functional.h>

#include <cmath>
#include <cstring>

#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/call_values.h"
#include "openflipper/core/concurrent_change_error.h"
#include "openflipper/core/file_system_error.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/job.h"
#include "openflipper/core/logger.h"
#include "openflipper/core/memory_budget.h"
#include "openflipper/core/object_properties.h"
#include "openflipper/core/text.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/input_device.h"
#include "openflipper/core/type_registry.h"

namespace of::py_bind {

namespace {

py::object event_to_python(const std::string& name, const std::any& e) {
    py::dict d;
    d["type"] = name;
    if (auto* a = std::any_cast<ObjectAdded>(&e)) d["id"] = a->id;
    else if (auto* r = std::any_cast<ObjectRemoved>(&e)) d["id"] = r->id;
    else if (auto* u = std::any_cast<ObjectUpdated>(&e)) {
        d["id"] = u->id;
        d["update"] = uint32_t(u->type);
    } else if (auto* c = std::any_cast<CommandRecorded>(&e)) {
        d["seq"] = c->command->seq;
        d["op"] = c->command->op;
        d["label"] = c->command->label();
        d["command"] = py::cast(std::const_pointer_cast<Command>(c->command));
    }
    else if (auto* j = std::any_cast<JobProgressEvent>(&e)) {
        d["job"] = j->job_id;
        d["progress"] = j->fraction;
        d["stage"] = j->stage;
    } else if (auto* dev = std::any_cast<DeviceEvent>(&e)) d["payload"] = device_event_to_python(*dev);
    else if (auto* p = std::any_cast<std::shared_ptr<py::object>>(&e)) d["payload"] = **p;
    return d;
}

py::dict param_to_dict(const ParamSpec& p) {
    py::dict d;
    d["name"] = p.name;
    d["type"] = value_type_name(p.type);
    d["doc"] = p.doc;
    d["default"] = from_value(p.default_value, nullptr);
    d["required"] = p.required;
    d["min"] = p.min ? from_value(p.bound(*p.min), nullptr) : py::none();
    d["max"] = p.max ? from_value(p.bound(*p.max), nullptr) : py::none();
    d["choices"] = p.choices;
    d["object_type"] = p.object_type;
    return d;
}

py::dict function_to_dict(const FunctionSpec& f) {
    py::dict d;
    d["plugin"] = f.plugin;
    d["name"] = f.name;
    d["doc"] = f.doc;
    d["changes_scene"] = f.changes_scene;
    d["long_running"] = f.long_running;
    py::list params;
    for (auto& p : f.params) params.append(param_to_dict(p));
    d["params"] = params;
    return d;
}

// A name is text: a str (not bytes), without surrogates.
Value name_value(const py::object& n) {
    if (!py::isinstance<py::str>(n))
        throw py::type_error("name must be a str, got " + std::string(py::str(py::type::handle_of(n).attr("__name__"))) +
                             (py::isinstance<py::bytes>(n) ? " (decode it first, e.g. b.decode('utf-8', 'replace'))" : ""));
    Py_ssize_t size = 0;
    const char* utf8 = PyUnicode_AsUTF8AndSize(n.ptr(), &size);
    if (!utf8) {
        PyErr_Clear();
        throw py::value_error("name must be text; " + std::string(py::repr(n)) + " holds characters that are not (surrogates)");
    }
    return std::string(utf8, size_t(size));
}

// Numbers for base_color and transform: None, a sequence or an array (checked by the property table).
Value numbers_value(const py::object& v, const char* what) {
    if (v.is_none()) return std::monostate{};
    py::module_ np = py::module_::import("numpy");
    py::array a;
    try {
        a = np.attr("asarray")(v, "float64");
    } catch (py::error_already_set&) {
        throw py::type_error(std::string(what) + " must be numbers, got " + std::string(py::repr(v)).substr(0, 80) +
                             (std::string(what) == "base_color" ? " (an RGB or RGBA sequence in 0..1, or None)" : ""));
    }
    return to_array(a);
}

Value texture_value(const py::object& image) {
    if (image.is_none()) return std::monostate{};
    py::array a = py::array::ensure(image);
    if (!a) throw py::type_error("texture must be an (H, W, 3) or (H, W, 4) uint8 image");
    if (a.dtype().kind() != 'u' || a.itemsize() != 1)
        throw py::type_error("texture must be uint8 (0..255), got dtype " + std::string(py::str(a.dtype())));
    return to_array(a);
}

// openflipper.Cancelled, the Python class of of::Cancelled.
py::handle cancelled_type() {
    static py::handle type = py::object(py::module_::import("openflipper._core").attr("Cancelled")).release();  // kept for the process
    return type;
}

// While a Python function runs as a job: cancelling the job raises
// Cancelled in the function's thread (at its next bytecode), since Python
// code polls no cancel flag. Made and ended under the GIL, which the hook
// takes too, so it never fires once the function has returned.
class CancelInPython {
public:
    explicit CancelInPython(Progress& progress) : job_(dynamic_cast<Job*>(&progress)) {
        if (!job_) return;
        if (job_->cancel_requested()) throw Cancelled();
        const unsigned long thread = PyThread_get_thread_ident();
        auto active = active_;
        job_->set_cancel_hook([thread, active] {
            if (!Py_IsInitialized()) return;
            py::gil_scoped_acquire gil;
            if (*active) PyThreadState_SetAsyncExc(thread, cancelled_type().ptr());
        });
    }
    ~CancelInPython() {
        *active_ = false;
        if (job_) job_->set_cancel_hook(nullptr);
    }
    CancelInPython(const CancelInPython&) = delete;
    CancelInPython& operator=(const CancelInPython&) = delete;

private:
    Job* job_;
    std::shared_ptr<bool> active_ = std::make_shared<bool>(true);
};

}  // namespace

void bind_core(py::module_& m) {
    // InvalidInput and IndexOutOfRange derive from std::invalid_argument and
    // std::out_of_range, which pybind11 already maps to ValueError / IndexError.
    py::register_exception<FileFormatError>(m, "FileFormatError", PyExc_ValueError);
    py::register_exception<ObjectDeletedError>(m, "ObjectDeletedError", PyExc_RuntimeError);
    py::register_exception<PluginError>(m, "PluginError", PyExc_RuntimeError);
    py::register_exception<Cancelled>(m, "Cancelled", PyExc_RuntimeError);
    py::register_exception<ConcurrentChangeError>(m, "ConcurrentChangeError", PyExc_RuntimeError);
    py::register_exception<MemoryLimitError>(m, "MemoryLimitError", PyExc_MemoryError);
    // OSError(errno, text, path) is the subclass its errno names (PermissionError, IsADirectoryError...).
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const FileSystemError& e) {
            py::object error = py::handle(PyExc_OSError)(e.code(), e.action() + " (" + std::strerror(e.code()) + ")", fs_str(e.path()));
            PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
        }
    });

    py::enum_<UpdateType> update(m, "Update", py::arithmetic(), "What changed on an object (a bitmask).");
    update
        .value("NONE", UpdateType::None)
        .value("GEOMETRY", UpdateType::Geometry)
        .value("TOPOLOGY", UpdateType::Topology)
        .value("SELECTION", UpdateType::Selection)
        .value("COLOR", UpdateType::Color)
        .value("TEXTURE", UpdateType::Texture)
        .value("VISIBILITY", UpdateType::Visibility)
        .value("TRANSFORM", UpdateType::Transform)
        .value("NAME", UpdateType::Name)
        .value("NORMALS", UpdateType::Normals)
        .value("FLAGS", UpdateType::Flags)
        .value("PARENT", UpdateType::Parent)
        .value("ALL", UpdateType::All);
    // Flags combine with | and & (Update.GEOMETRY | Update.NORMALS), as an int bitmask.
    auto bits = [](const py::object& h) -> uint32_t { return py::int_(h).cast<uint32_t>(); };
    update.def("__or__", [bits](UpdateType a, const py::object& b) { return uint32_t(a) | bits(b); })
        .def("__ror__", [bits](UpdateType a, const py::object& b) { return uint32_t(a) | bits(b); })
        .def("__and__", [bits](UpdateType a, const py::object& b) { return uint32_t(a) & bits(b); })
        .def("__rand__", [bits](UpdateType a, const py::object& b) { return uint32_t(a) & bits(b); });
    m.def("update_type_names", [](uint32_t t) { return update_type_names(UpdateType(t)); },
          "'GEOMETRY|SELECTION' style name of an update bitmask.");

    py::class_<DataObject, std::shared_ptr<DataObject>>(m, "DataObject", "Base of every object a Scene holds.")
        .def_property_readonly("id", [](DataObject& o) { return alive(o).id(); }, "Id in its scene (-1 before it is added).")
        .def_property_readonly("type_name", [](DataObject& o) { return alive(o).type_name(); }, "Registered type name.")
        .def("show_scalars",
             [](py::object self, py::args args, py::kwargs kwargs) {
                 return py::module_::import("openflipper.scalars").attr("show_scalars")(self, *args, **kwargs);
             },
             "show_scalars(values, cmap='viridis', *, vmin=None, vmax=None, width=640, height=480): colors the "
             "object by one value per vertex (or face) through a colormap and shows its scene (openflipper.scalars).")
        .def_property(
            "name", [](DataObject& o) { return alive(o).name(); },
            [](DataObject& o, const py::object& n) { set_property(o, "name", name_value(n)); }, "The object's name (text: a str).")
        .def_property_readonly("source_path", [](DataObject& o) { return fs_str(alive(o).source_path()); },
                               "File it was loaded from (as os.fsdecode gives it).")
        .def_property(
            "visible", [](DataObject& o) { return alive(o).visible(); }, [](DataObject& o, bool v) { set_property(o, "visible", v); })
        .def_property(
            "base_color",
            [](DataObject& o) -> py::object {
                auto& c = alive(o).appearance().base_color;
                if (!c) return py::none();
                return py::make_tuple((*c)[0], (*c)[1], (*c)[2], (*c)[3]);
            },
            [](DataObject& o, py::object value) { set_property(o, "base_color", numbers_value(value, "base_color")); },
            "RGBA surface color in 0..1 (None: the renderer's default).")
        .def_property(
            "opacity", [](DataObject& o) { return double(alive(o).appearance().opacity); },
            [](DataObject& o, double value) { set_property(o, "opacity", Value(value)); },
            "Opacity in 0..1 (1: opaque), times the base color's alpha. Below 1 the object is translucent: "
            "'dual_depth_peeling' composites it exactly, 'weighted_oit' approximately, the other renderers blend it sorted per object.")
        .def_property(
            "line_color",
            [](DataObject& o) -> py::object {
                auto& c = alive(o).appearance().line_color;
                if (!c) return py::none();
                return py::make_tuple((*c)[0], (*c)[1], (*c)[2], (*c)[3]);
            },
            [](DataObject& o, py::object value) { set_property(o, "line_color", numbers_value(value, "line_color")); },
            "RGBA of the object's wireframe and hidden-line lines in 0..1, alpha their opacity (blended below 1); "
            "None: the default (dark lines over a surface, the base color alone).")
        .def_property(
            "line_width", [](DataObject& o) { return double(alive(o).appearance().line_width); },
            [](DataObject& o, double value) { set_property(o, "line_width", Value(value)); },
            "Width of the object's wireframe and hidden-line lines in pixels, (0, 64] (default 1).")
        .def_property(
            "point_size", [](DataObject& o) { return from_value(get_object_property(alive(o), "point_size"), nullptr); },
            [](DataObject& o, const py::object& v) { set_property(o, "point_size", to_value(v)); },
            "Size in pixels, (0, 256], of the points drawn for this object and, on a Group, its children that set "
            "none (a state node for the subtree); None: inherited (default 4).")
        .def_property(
            "depth_test", [](DataObject& o) { return from_value(get_object_property(alive(o), "depth_test"), nullptr); },
            [](DataObject& o, const py::object& v) { set_property(o, "depth_test", to_value(v)); },
            "False: the object (a Group: its subtree) draws over whatever lies in front of it; None: inherited (default True).")
        .def_property(
            "backface_culling", [](DataObject& o) { return from_value(get_object_property(alive(o), "backface_culling"), nullptr); },
            [](DataObject& o, const py::object& v) { set_property(o, "backface_culling", to_value(v)); },
            "True: faces turned away from the camera are not drawn, for the object (a Group: its subtree); None: inherited "
            "(default False).")
        .def_property(
            "show_bounding_box", [](DataObject& o) { return alive(o).appearance().show_bounding_box; },
            [](DataObject& o, bool v) { set_property(o, "show_bounding_box", v); },
            "Draws the object's bounding box (a Group's: its subtree's) in its own coordinates, as yellow lines.")
        .def_property(
            "show_coordsys", [](DataObject& o) { return alive(o).appearance().show_coordsys; },
            [](DataObject& o, bool v) { set_property(o, "show_coordsys", v); },
            "Draws the object's coordinate axes at its origin: x red, y green, z blue, as long as half its box's "
            "largest side (1 when it is empty).")
        .def_property_readonly(
            "world_transform",
            [](DataObject& o) {
                auto to_world = world_transform(alive(o));
                py::array_t<double> out({4, 4});
                auto r = out.mutable_unchecked<2>();
                for (int row = 0; row < 4; ++row)
                    for (int c = 0; c < 4; ++c) r(row, c) = to_world[size_t(c * 4 + row)];
                return out;
            },
            "4x4 matrix from object to world coordinates: its groups' transforms, outermost first, times its own "
            "(row-major numpy copy).")
        .def_property(
            "texture",
            [](DataObject& o) -> py::object {
                auto& t = alive(o).appearance().texture;
                if (!t) return py::none();
                py::array_t<uint8_t> a({t->height, t->width, 4});
                std::copy(t->rgba.begin(), t->rgba.end(), a.mutable_data());
                return a;
            },
            [](DataObject& o, py::object image) { set_property(o, "texture", texture_value(image)); },
            "The texture image, (H, W, 4) uint8 (a copy), or None. Set an (H, W, 3|4) uint8 image (row 0 at the top; uv "
            "(0, 0) is its bottom-left), shown in the 'textured' draw mode with the mesh's texcoords, or None.")
        .def(
            "set_texture", [](DataObject& o, py::object image) { set_property(o, "texture", texture_value(image)); }, py::arg("image"),
            "The same as obj.texture = image.")
        .def("clear_texture", [](DataObject& o) { set_property(o, "texture", Value{}); }, "Removes the texture.")
        .def_property(
            "target", [](DataObject& o) { return alive(o).target(); }, [](DataObject& o, bool v) { set_property(o, "target", v); },
            "Selections and algorithms of the app act on target objects.")
        .def_property(
            "source", [](DataObject& o) { return alive(o).source(); }, [](DataObject& o, bool v) { set_property(o, "source", v); },
            "The input of two-object algorithms.")
        .def_property(
            "transform", [](DataObject& o) { return from_array(std::get<NdArray>(get_object_property(alive(o), "transform"))).attr("copy")(); },
            [](DataObject& o, const py::object& a) { set_property(o, "transform", numbers_value(a, "transform")); },
            "4x4 model matrix (row-major numpy copy; OpenGL conventions).")
        .def_property_readonly("parent_id", [](DataObject& o) { return alive(o).parent(); }, "Id of the parent Group or -1.")
        .def_property_readonly("deleted", &DataObject::deleted, "True once removed from its scene.")
        .def_property_readonly("in_scene", [](DataObject& o) { return o.scene() != nullptr; })
        .def("bounding_box",
             [](DataObject& o) -> py::object {
                 auto b = alive(o).bounding_box();
                 if (!b.valid) return py::none();
                 return py::make_tuple(b.min, b.max);
             },
             "(min, max) corners in object space, or None when empty.")
        .def("update", [](DataObject& o, uint32_t t) { announce(o, UpdateType(t)); }, py::arg("what") = uint32_t(UpdateType::All),
             "Announces a change made through numpy views (Update.GEOMETRY, ...); recorded. Meshes recompute their "
             "normals after GEOMETRY unless NORMALS is announced with it (the same when the log is replayed).")
        .def(
            "set_array",
            [](DataObject& o, const std::string& name, const py::array& values) { set_array(o, name, to_array(values)); },
            py::arg("name"), py::arg("values"),
            "Copies values (the array's dtype and shape exactly) into one of the object's arrays ('points', "
            "'vertex_colors', 'selection.vertices', ...) and announces it; recorded. Nothing is derived (normals stay).")
        .def("__repr__", [](DataObject& o) {
            if (o.deleted()) return std::string("<deleted object>");
            return "<" + o.type_name() + " " + python_str_literal(o.name()) + " id=" + std::to_string(o.id()) + ">";
        });

    py::class_<GroupObject, DataObject, std::shared_ptr<GroupObject>>(m, "Group", "A named group of objects.")
        .def(py::init<>());

    py::class_<Scene, std::shared_ptr<Scene>>(m, "_Scene", "C++ scene; use openflipper.Scene.")
        .def(py::init<>())
        .def("_add",
             [](Scene& s, std::shared_ptr<DataObject> o, ObjectId parent) {
                 py::gil_scoped_release nogil;  // encoding a big object for the log copies its arrays
                 return s.add_shared(std::move(o), parent);
             },
             py::arg("obj"), py::arg("parent") = kNoObject)
        .def("_remove", &Scene::remove)
        .def("_clear", &Scene::clear)
        .def("object", [](Scene& s, ObjectId id) { return s.shared(id); }, py::arg("id"),
             "The object with this id; raises ObjectDeletedError if it was removed.")
        .def("contains", &Scene::contains)
        .def("ids", &Scene::ids)
        .def("children", &Scene::children)
        .def("_set_parent", &Scene::set_parent)
        .def("_load",
             [](Scene& s, const py::object& path, bool force_triangles, const std::string& prefer) {
                 FileOptions opts;
                 opts.force_triangles = force_triangles;
                 opts.prefer_type = prefer;
                 std::string p = fs_path(path);
                 ObjectId id;
                 {
                     py::gil_scoped_release nogil;
                     id = s.load(p, opts);
                 }
                 return s.shared(id);
             },
             py::arg("path"), py::arg("force_triangles") = false, py::arg("prefer_type") = "")
        .def("_save",
             [](Scene& s, ObjectId id, const py::object& path, bool binary) {
                 FileOptions opts;
                 opts.binary = binary;
                 std::string p = fs_path(path);
                 py::gil_scoped_release nogil;
                 s.save(id, p, opts);
             },
             py::arg("id"), py::arg("path"), py::arg("binary") = true)
        .def("_updated", [](Scene& s, ObjectId id, uint32_t t) { s.updated(id, UpdateType(t)); })
        .def("_bounding_box",
             [](Scene& s) -> py::object {
                 auto b = s.bounding_box();
                 if (!b.valid) return py::none();
                 return py::make_tuple(b.min, b.max);
             })
        .def("_call",
             [](Scene& s, const std::string& plugin, const std::string& name, py::args args, py::kwargs kwargs) {
                 const std::string function = plugin + "." + name;
                 std::vector<Value> positional = positional_values(function, args);
                 Args keywords = keyword_values(function, kwargs);
                 Value result;
                 {
                     py::gil_scoped_release nogil;
                     result = FunctionRegistry::instance().call(s, plugin, name, positional, keywords);
                 }
                 return from_value(result, &s);
             })
        .def("subscribe",
             [](Scene& s, const std::string& name, py::function fn) {
                 auto held = hold(fn);
                 return s.events().subscribe_raw(name, [held](const std::string& n, const std::any& e) {
                     py::gil_scoped_acquire gil;
                     (*held)(event_to_python(n, e));
                 });
             },
             py::arg("event"), py::arg("callback"),
             "Calls callback(dict) for each event of this name ('ObjectUpdated', '*' for all). Returns an id.")
        .def("unsubscribe", [](Scene& s, int id) { s.events().unsubscribe(id); })
        .def("publish",
             [](Scene& s, const std::string& name, py::object payload) { s.events().publish_custom(name, hold(payload)); },
             "Dispatches a custom event now.")
        .def("post",
             [](Scene& s, const std::string& name, py::object payload) { s.events().post_custom(name, hold(payload)); },
             "Queues a custom event (thread-safe); delivered by process_events().")
        .def("process_events",
             [](Scene& s) {
                 py::gil_scoped_release nogil;
                 return s.events().process_events();
             },
             "Delivers queued events; returns how many.");

    // Function registry: the Python side wraps these in scene.plugins.<p>.<f>.
    m.def("functions",
          [](const std::string& plugin) {
              py::list out;
              for (auto* f : FunctionRegistry::instance().functions(plugin)) out.append(function_to_dict(*f));
              return out;
          },
          py::arg("plugin") = "", "Registered functions (all, or one plug-in's) with their parameter specs.");
    m.def("register_function",
          [](const std::string& plugin, const std::string& name, const std::string& doc, py::list params, bool changes_scene,
             bool long_running, py::function fn) {
              FunctionSpec spec;
              spec.plugin = plugin;
              spec.name = name;
              spec.doc = doc;
              spec.changes_scene = changes_scene;
              spec.long_running = long_running;
              for (auto item : params) {
                  auto d = item.cast<py::dict>();
                  ParamSpec p = param(d["name"].cast<std::string>(), parse_value_type(d["type"].cast<std::string>()),
                                      d.contains("doc") ? d["doc"].cast<std::string>() : "",
                                      d.contains("default") ? to_value(d["default"]) : Value{});
                  if (d.contains("required")) p.required = d["required"].cast<bool>();
                  if (d.contains("min") && !d["min"].is_none()) p.min = d["min"].cast<double>();
                  if (d.contains("max") && !d["max"].is_none()) p.max = d["max"].cast<double>();
                  if (d.contains("choices")) p.choices = d["choices"].cast<std::vector<std::string>>();
                  if (d.contains("object_type")) p.object_type = d["object_type"].cast<std::string>();
                  spec.params.push_back(p);
              }
              auto held = hold(fn);
              spec.fn = [held, qualified = plugin + "." + name](FunctionCall& call) -> Value {
                  py::gil_scoped_acquire gil;
                  py::dict kwargs;
                  for (auto& [k, v] : call.args) kwargs[py::str(k)] = from_value(v, &call.scene);
                  py::object scene = py::cast(&call.scene, py::return_value_policy::reference);
                  const CancelInPython cancel_here(call.progress);
                  try {
                      return result_value(qualified, (*held)(scene, **kwargs));
                  } catch (py::error_already_set& e) {
                      if (e.matches(cancelled_type())) throw Cancelled();
                      throw;
                  }
              };
              FunctionRegistry::instance().add(std::move(spec));
          },
          py::arg("plugin"), py::arg("name"), py::arg("doc"), py::arg("params"), py::arg("changes_scene"),
          py::arg("long_running"), py::arg("fn"), "Registers a Python function in the C++ function registry.");
    m.def("unregister_plugin_functions", [](const std::string& plugin) { FunctionRegistry::instance().remove_plugin(plugin); });

    // Logger bridge: C++ records go to Python's logging through a sink.
    m.def("add_log_sink",
          [](py::function fn) {
              auto held = hold(fn);
              return Logger::instance().add_sink([held](const LogRecord& r) {
                  if (!Py_IsInitialized()) return;
                  py::gil_scoped_acquire gil;
                  try {
                      (*held)(int(r.level), r.source, r.message);
                  } catch (py::error_already_set& e) {
                      e.discard_as_unraisable("openflipper log sink");
                  }
              });
          },
          "Installs fn(level, source, message) as a log sink; returns its id.");
    m.def("remove_log_sink", [](int id) { Logger::instance().remove_sink(id); });
    m.def("log", [](int level, const std::string& src, const std::string& msg) { Logger::instance().log(LogLevel(level), src, msg); });
    m.def("set_log_level", [](int level) { Logger::instance().set_level(LogLevel(level)); });
    m.def("log_count", [](int at_least) { return Logger::instance().count(LogLevel(at_least)); },
          "How many records at or above this level were logged since start.");
    m.def("type_names", [] { return TypeRegistry::instance().names(); }, "Registered data type names.");
}

}  // namespace of::py_bind

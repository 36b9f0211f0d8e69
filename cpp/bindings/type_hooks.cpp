// Bindings of the type table's hooks: DataObject.info() through the type's
// info hook, the ArrayObject class (named arrays as writable numpy views),
// types defined wholly in Python (_register_type: an ArrayObject schema
// plus Python info and geometry functions, drawn by GeometryNode and the
// array GPU builder, selected by the array selector) and the encode hook
// (_type_encode; of.decode_object decodes). openflipper/data_types.py wraps
// them as of.register_type. Writes go through the scene while the object is
// in one (set_array, update, writes through views: recorded, recorder.h).
#include <pybind11/functional.h>

#include "openflipper/bindings/bindings.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/type_registry.h"
#include "openflipper/types/array_object.h"
#ifdef OF_HAVE_scenegraph
#include "openflipper/scenegraph/geometry_node.h"
#include "openflipper/scenegraph/node_factory.h"
#endif
#ifdef OF_HAVE_render
#include "openflipper/render/array_gpu.h"
#endif
#ifdef OF_HAVE_selection
#include "openflipper/selection/array_selector.h"
#endif

namespace of::py_bind {

namespace {

constexpr const char* kSelectionPrefix = "selection.";

TypeHooks hooks_of(const std::string& type) { return TypeRegistry::instance().get(type).hooks; }

// The Python object of an object a hook is called with: the scene's handle
// when it is in one, else the wrapper Python already holds.
py::object python_object(const DataObject& obj) {
    if (obj.scene() && obj.scene()->contains(obj.id())) return py::cast(obj.scene()->shared(obj.id()));
    return py::cast(const_cast<DataObject*>(&obj), py::return_value_policy::reference);
}

// Runs a Python hook with the GIL; its exceptions become InvalidInput naming the type and hook.
template <class F>
auto call_hook(const DataObject& obj, const char* hook, F&& f) {
    py::gil_scoped_acquire gil;
    try {
        return f(python_object(obj));
    } catch (py::error_already_set& e) {  // the exception's type and message, not pybind11's traceback
        std::string what = py::str(e.type().attr("__name__")).cast<std::string>() + ": " + py::str(e.value()).cast<std::string>();
        throw InvalidInput(obj.type_name() + " " + hook + " hook failed: " + what);
    } catch (py::builtin_exception& e) {
        throw InvalidInput(obj.type_name() + " " + hook + " hook failed: " + e.what());
    }
}

py::array array_view(const std::shared_ptr<ArrayObject>& self, const std::string& name) {
    ArrayObject& o = alive(*self);
    py::capsule owner = watched_owner(self, name, o.storage(name));  // writes through the view are recorded
    auto shape = o.shape(name);
    std::vector<py::ssize_t> dims(shape.begin(), shape.end()), strides(dims.size());
    py::ssize_t step = py::ssize_t(dtype_size(o.spec(name).dtype));
    for (size_t i = dims.size(); i-- > 0;) {
        strides[i] = step;
        step *= dims[i];
    }
    static std::byte dummy[16] = {};
    std::byte* data = o.data(name);
    return py::array(py::dtype(dtype_name(o.spec(name).dtype)), dims, strides, data ? data : dummy, owner);
}

// obj.set_array(name, values): values cast to the array's dtype (no lossy
// casts), then set as any object's array is (recorded in a scene).
void set_array_from_python(ArrayObject& o, const std::string& name, py::handle values) {
    const ArraySpec& spec = o.spec(name);
    py::module_ np = py::module_::import("numpy");
    py::array a;
    try {
        a = np.attr("ascontiguousarray")(np.attr("asarray")(values).attr("astype")(dtype_name(spec.dtype), py::arg("casting") = "same_kind"));
    } catch (py::error_already_set& e) {
        throw py::type_error(o.type_name() + " array '" + name + "' holds " + dtype_name(spec.dtype) + ": " + e.what());
    }
    set_array(o, name, to_array(a));
}

// obj.selection.<part>: the arrays named "selection.<part>".
struct ArraySelection {
    std::shared_ptr<ArrayObject> obj;
};

DrawArrays draw_arrays(const py::object& result, const std::string& type) {
    if (!py::isinstance<py::dict>(result))
        throw py::type_error(type + " geometry must return a dict of arrays (points, lines, triangles, colors, normals)");
    DrawArrays d;
    py::module_ np = py::module_::import("numpy");
    for (auto [key, value] : result.cast<py::dict>()) {
        std::string k = py::str(key);
        if (value.is_none()) continue;
        NdArray a = to_array(np.attr("asarray")(value));
        if (k == "points") d.points = a;
        else if (k == "lines") d.lines = a;
        else if (k == "triangles") d.triangles = a;
        else if (k == "colors") d.colors = a;
        else if (k == "normals") d.normals = a;
        else throw py::value_error(type + " geometry returned an unknown key '" + k + "' (points, lines, triangles, colors, normals)");
    }
    return d;
}

std::vector<ArraySpec> schema_from(const py::list& arrays) {
    std::vector<ArraySpec> schema;
    for (auto item : arrays) {
        auto t = item.cast<py::tuple>();  // (name, dtype, row shape, update)
        ArraySpec s;
        s.name = t[0].cast<std::string>();
        s.dtype = parse_dtype(t[1].cast<std::string>());
        s.row_shape = t[2].cast<std::vector<int64_t>>();
        s.update = UpdateType(t[3].cast<uint32_t>());
        schema.push_back(std::move(s));
    }
    return schema;
}

py::dict encoded_to_python(const EncodedObject& e) {
    py::dict arrays;
    for (auto& [name, a] : e.arrays) arrays[py::str(name)] = from_array(a);
    py::dict d;
    d["type"] = e.type;
    d["arrays"] = arrays;
    d["attributes"] = from_value(Value(e.attributes), nullptr);
    return d;
}

void bind_array_object(py::module_& m) {
    py::class_<ArraySelection>(m, "ArraySelection", "Selection masks of an ArrayObject (its arrays named 'selection.<part>').")
        .def("__getattr__",
             [](ArraySelection& s, const std::string& part) -> py::object {
                 if (!alive(*s.obj).has_array(kSelectionPrefix + part))
                     throw py::attribute_error(s.obj->type_name() + " has no selection mask '" + part + "'");
                 return array_view(s.obj, kSelectionPrefix + part);
             })
        .def("__setattr__", [](ArraySelection& s, const std::string& part, py::object values) {
            alive(*s.obj).spec(kSelectionPrefix + part);  // refuses an unknown mask, naming the arrays
            py::cast(s.obj).attr("set_array")(kSelectionPrefix + part, values);  // as obj.set_array does (recorded)
        })
        .def("__dir__", [](ArraySelection& s) {
            std::vector<std::string> parts;
            for (auto& spec : alive(*s.obj).schema())
                if (spec.name.rfind(kSelectionPrefix, 0) == 0) parts.push_back(spec.name.substr(std::string(kSelectionPrefix).size()));
            return parts;
        });

    py::class_<ArrayObject, DataObject, std::shared_ptr<ArrayObject>>(
        m, "ArrayObject",
        "An object of named, typed arrays (the objects of types registered with of.register_type). Each array is "
        "obj.<name> (or obj.array(name)): a writable numpy view of the object's own storage; masks named "
        "'selection.<part>' are obj.selection.<part>. Call obj.update(...) after writing through a view.")
        .def_property_readonly("array_names", [](ArrayObject& o) {
            std::vector<std::string> names;
            for (auto& s : alive(o).schema()) names.push_back(s.name);
            return names;
        })
        .def_property_readonly("array_updates", [](ArrayObject& o) {
            py::dict d;
            for (auto& s : alive(o).schema()) d[py::str(s.name)] = uint32_t(s.update);
            return d;
        }, "{array name: the Update a write through its view stands for}.")
        .def("array", &array_view, py::arg("name"), "Writable view of one array, shape (rows, *row_shape), no copy.")
        .def("set_array", [](ArrayObject& o, const std::string& name, py::object values) { set_array_from_python(alive(o), name, values); },
             py::arg("name"), py::arg("values"),
             "Copies values in (cast to the array's dtype, refusing lossy casts); a new row count gives the array new "
             "storage (views taken before keep the old). Announces the array's update (and TOPOLOGY for a new row count); "
             "recorded while the object is in a scene.")
        .def_property(
            "attributes", [](ArrayObject& o) { return from_value(Value(alive(o).attributes), nullptr); },
            [](ArrayObject& o, py::dict d) {
                if (alive(o).scene())  // no command records them: a replay would miss them
                    throw InvalidInput(o.type_name() + " attributes are set before the object is added to a scene (they are encoded with it)");
                o.attributes = std::get<ValueDict>(to_value(d));
            },
            "Small scalars kept with the arrays (a copy; assign a dict to replace them, before scene.add).")
        .def("__getattr__", [](std::shared_ptr<ArrayObject> self, const std::string& name) -> py::object {
            if (alive(*self).has_array(name)) return array_view(self, name);
            for (auto& s : self->schema())
                if (name == "selection" && s.name.rfind(kSelectionPrefix, 0) == 0) return py::cast(ArraySelection{self});
            throw py::attribute_error("'" + self->type_name() + "' object has no attribute '" + name + "'");
        });
}

}  // namespace

void bind_type_hooks(py::module_& m) {
    bind_array_object(m);

    auto data_object = py::reinterpret_borrow<py::class_<DataObject, std::shared_ptr<DataObject>>>(m.attr("DataObject"));
    data_object.def(
        "info",
        [](DataObject& o) {
            TypeHooks h = hooks_of(alive(o).type_name());
            if (!h.info) throw InvalidInput(o.type_name() + " gives no info (its type has no info hook)");
            ValueDict d;
            {
                py::gil_scoped_release nogil;
                d = h.info(o);
            }
            return from_value(Value(d), nullptr);
        },
        "Counts and measures of the object, from its type's info hook.");

    m.def("_create_object", [](const std::string& type) -> std::shared_ptr<DataObject> {
        TypeHooks h = hooks_of(type);
        if (!h.create) throw InvalidInput(type + " objects cannot be created (its type has no create hook)");
        return std::shared_ptr<DataObject>(h.create());
    }, py::arg("type"), "A new, empty object of a registered type.");

    m.def("_type_encode", [](DataObject& o) {
        TypeHooks h = hooks_of(alive(o).type_name());
        if (!h.encode) throw InvalidInput(o.type_name() + " objects cannot be encoded (its type has no encode hook)");
        return encoded_to_python(h.encode(o));
    }, py::arg("obj"), "{'type', 'arrays', 'attributes'}: the object's whole data, from its type's encode hook (copies).");

    m.def("_type_info", [](const std::string& name) {
        TypeInfo t = TypeRegistry::instance().get(name);
        py::dict d;
        d["name"] = t.name;
        d["description"] = t.description;
        d["draw_modes"] = t.hooks.draw_modes;
        py::list hooks;
        const std::pair<const char*, bool> slots[] = {
            {"create", bool(t.hooks.create)}, {"info", bool(t.hooks.info)},     {"encode", bool(t.hooks.encode)},
            {"decode", bool(t.hooks.decode)}, {"arrays", bool(t.hooks.arrays)}, {"assign_array", bool(t.hooks.assign_array)},
            {"derive", bool(t.hooks.derive)}, {"node", bool(t.hooks.node)},     {"gpu", bool(t.hooks.gpu)},       {"selector", bool(t.hooks.selector)}};
        for (auto [slot, set] : slots)
            if (set) hooks.append(slot);
        d["hooks"] = hooks;
        return d;
    }, py::arg("name"), "A registered type's name, description, draw modes and the hooks it fills.");

    m.def(
        "_register_type",
        [](const std::string& name, const std::string& description, py::list arrays, std::vector<std::string> draw_modes,
           py::object info, py::object geometry, py::list selection, const std::string& occluder) {
            TypeInfo t;
            t.name = name;
            t.description = description;
            t.hooks = array_object_hooks(name, schema_from(arrays));
            for (auto& mode : draw_modes) {
#ifdef OF_HAVE_scenegraph
                parse_draw_mode(mode);  // refuses an unknown name now, listing the valid ones
#endif
                t.hooks.draw_modes.push_back(mode);
            }
            if (!info.is_none()) {
                auto fn = hold(info);
                t.hooks.info = [fn](const DataObject& obj) {
                    return call_hook(obj, "info", [&](py::object self) {
                        Value v = to_value((*fn)(self));
                        if (!std::holds_alternative<ValueDict>(v)) throw py::type_error("info must return a dict");
                        return std::get<ValueDict>(v);
                    });
                };
            }
#if defined(OF_HAVE_scenegraph) && defined(OF_HAVE_render)
            if (!geometry.is_none()) {
                auto fn = hold(geometry);
                t.hooks.node = node_factory<GeometryNode>();
                t.hooks.gpu = array_gpu([fn](const DataObject& obj) {
                    return call_hook(obj, "geometry", [&](py::object self) { return draw_arrays((*fn)(self), obj.type_name()); });
                });
            }
#endif
#ifdef OF_HAVE_selection
            std::vector<sel::ArrayPrimitive> prims;
            for (auto item : selection) {
                auto p = item.cast<py::tuple>();  // (name, positions, elements, mask)
                prims.push_back({p[0].cast<std::string>(), p[1].cast<std::string>(), p[2].cast<std::string>(), p[3].cast<std::string>()});
            }
            if (!prims.empty()) t.hooks.selector = sel::array_selector(std::move(prims), occluder);
#endif
            TypeRegistry::instance().add(std::move(t));
        },
        py::arg("name"), py::arg("description"), py::arg("arrays"), py::arg("draw_modes"), py::arg("info"), py::arg("geometry"),
        py::arg("selection"), py::arg("occluder"),
        "Registers a type of ArrayObjects with Python hooks (use openflipper.register_type).");
    m.def("_unregister_type", [](const std::string& name) { TypeRegistry::instance().remove(name); }, py::arg("name"));
}

}  // namespace of::py_bind

// Value <-> Python conversions and small shared helpers.
#include <cstdint>
#include <cstring>

#include "openflipper/bindings/bindings.h"
#include "openflipper/core/object_properties.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/type_registry.h"

namespace of::py_bind {

namespace {

std::string type_name(const py::handle& h) { return py::str(py::type::handle_of(h).attr("__name__")); }

Scalar to_scalar(const py::handle& h, const std::string& key) {
    if (h.is_none()) return std::monostate{};
    if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
    py::module_ np = py::module_::import("numpy");
    if (py::isinstance<py::int_>(h) || py::isinstance(h, np.attr("integer"))) {
        try {
            return h.cast<int64_t>();
        } catch (const py::cast_error&) {
            throw py::value_error("dict value '" + key + "' = " + std::string(py::repr(h)) + " does not fit a 64-bit integer");
        }
    }
    if (py::isinstance<py::float_>(h) || py::isinstance(h, np.attr("floating"))) return h.cast<double>();
    if (py::isinstance<py::str>(h)) return h.cast<std::string>();
    throw py::type_error("dict value '" + key + "' is a " + type_name(h) + "; dict values must be None, bool, int, float or str");
}

}  // namespace

NdArray to_array(const py::array& in) {
    py::module_ np = py::module_::import("numpy");
    py::array a = np.attr("ascontiguousarray")(in);
    std::string kind(1, a.dtype().kind());
    const auto item = size_t(a.itemsize());
    DType t;
    if (kind == "b") t = DType::Bool;
    else if (kind == "u" && item == 1) t = DType::UInt8;
    else if (kind == "u" && item == 4) t = DType::UInt32;
    else if (kind == "i" && item == 4) t = DType::Int32;
    else if ((kind == "i" && item == 8) || (kind == "i" && item < 8) || (kind == "u" && item == 2)) t = DType::Int64;
    else if (kind == "u" && item == 8) {  // indices from numpy on some platforms: taken where they fit int64
        if (a.size() > 0) {
            const py::object top = a.attr("max")();
            if (top.cast<uint64_t>() > uint64_t(INT64_MAX)) {
                const auto at = a.attr("argmax")().cast<int64_t>();
                throw py::value_error("a uint64 array holds " + std::string(py::str(top)) + " (element " + std::to_string(at) +
                                      "), beyond the 64-bit signed range that indices and counts take (up to 2**63-1)");
            }
        }
        t = DType::Int64;
    } else if (kind == "f" && item == 4) t = DType::Float32;
    else if (kind == "f" && item <= 8) t = DType::Float64;
    else
        throw py::type_error("arrays passed to plug-in functions must hold bools, integers or floats, got dtype " +
                             std::string(py::str(a.dtype())) + " (convert with numpy's astype)");
    if (dtype_size(t) != item) a = a.attr("astype")(dtype_name(t));
    std::vector<int64_t> shape(size_t(a.ndim()));
    for (size_t i = 0; i < shape.size(); ++i) shape[i] = int64_t(a.shape(py::ssize_t(i)));
    std::vector<std::byte> bytes(size_t(a.nbytes()));
    if (!bytes.empty()) std::memcpy(bytes.data(), a.data(), bytes.size());
    return NdArray::from_bytes(t, std::move(shape), std::move(bytes));
}

py::array from_array(const NdArray& a) {
    using Bytes = std::shared_ptr<const std::vector<std::byte>>;
    py::capsule owner(new Bytes(a.bytes), [](void* p) { delete static_cast<Bytes*>(p); });
    std::vector<py::ssize_t> shape(a.shape.begin(), a.shape.end()), strides(shape.size());
    py::ssize_t step = py::ssize_t(dtype_size(a.dtype));
    for (size_t i = shape.size(); i-- > 0;) {
        strides[i] = step;
        step *= shape[i];
    }
    static const std::byte dummy[8] = {};
    py::array out(py::dtype(dtype_name(a.dtype)), shape, strides, a.data() ? a.data() : dummy, owner);
    py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;  // shared bytes are immutable
    return out;
}

Value to_value(const py::handle& h) {
    if (h.is_none()) return std::monostate{};
    if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
    if (py::isinstance<DataObject>(h)) return ObjectRef{alive(h.cast<DataObject&>()).id()};
    if (py::isinstance<py::int_>(h)) {
        try {
            return h.cast<int64_t>();
        } catch (const py::cast_error&) {
            throw py::value_error("the integer " + std::string(py::repr(h)) + " does not fit 64 bits (range -2**63 .. 2**63-1)");
        }
    }
    if (py::isinstance<py::float_>(h)) return h.cast<double>();
    if (py::isinstance<py::str>(h)) return h.cast<std::string>();
    py::module_ np = py::module_::import("numpy");
    if (py::isinstance(h, np.attr("integer"))) return h.cast<int64_t>();
    if (py::isinstance(h, np.attr("floating"))) return h.cast<double>();
    if (py::isinstance<py::dict>(h)) {
        ValueDict d;
        for (auto [k, v] : h.cast<py::dict>()) {
            if (!py::isinstance<py::str>(k))
                throw py::type_error("dict keys passed to or from plug-in functions must be str, got " + type_name(k));
            d[k.cast<std::string>()] = to_scalar(v, k.cast<std::string>());
        }
        return d;
    }
    if (py::isinstance<py::array>(h)) return to_array(h.cast<py::array>());
    if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
        py::array a = np.attr("asarray")(h);
        if (a.ndim() > 1) {  // nested lists of numbers, as numpy reads them: ((0, 0, 0), (1, 0, 0))
            const char k = a.dtype().kind();
            if (k == 'b' || k == 'i' || k == 'u' || k == 'f') return to_array(a);
            throw py::type_error("nested lists passed to plug-in functions must hold numbers of one shape; got " +
                                 std::string(py::repr(h)).substr(0, 80));
        }
        if (a.ndim() != 1) throw py::type_error("lists passed to plug-in functions must be one-dimensional");
        if (a.size() == 0) return std::vector<int64_t>{};
        std::string kind(1, a.dtype().kind());
        if (kind == "b") return to_array(a);  // a mask, not indices: the registry says so where indices are expected
        if (kind == "i" || kind == "u") return a.attr("astype")("int64").cast<std::vector<int64_t>>();
        if (kind == "f") return a.attr("astype")("float64").cast<std::vector<double>>();
        for (auto item : h)  // name the element numpy could not type
            if (!py::isinstance<py::bool_>(item) && !py::isinstance<py::float_>(item) && py::isinstance<py::int_>(item))
                to_value(item);  // raises for an int beyond 64 bits
        throw py::type_error("lists passed to plug-in functions hold bools, ints or floats; got " +
                             std::string(py::repr(h)).substr(0, 80));
    }
    throw py::type_error("cannot pass a " + type_name(h) + " to a plug-in function");
}

py::object from_value(const Value& v, Scene* scene) {
    struct Visitor {
        Scene* scene;
        py::object operator()(std::monostate) const { return py::none(); }
        py::object operator()(bool b) const { return py::bool_(b); }
        py::object operator()(int64_t i) const { return py::int_(i); }
        py::object operator()(double d) const { return py::float_(d); }
        py::object operator()(const std::string& s) const { return py::str(s); }
        py::object operator()(const ObjectRef& r) const {
            if (!scene) return py::int_(r.id);
            return py::cast(scene->shared(r.id));
        }
        py::object operator()(const std::vector<int64_t>& l) const { return py::array_t<int64_t>(py::ssize_t(l.size()), l.data()); }
        py::object operator()(const std::vector<double>& l) const { return py::array_t<double>(py::ssize_t(l.size()), l.data()); }
        py::object operator()(const ValueDict& d) const {
            py::dict out;
            for (auto& [k, x] : d) out[py::str(k)] = std::visit([this](const auto& y) { return (*this)(y); }, x);
            return out;
        }
        py::object operator()(const NdArray& a) const { return from_array(a); }
    };
    return std::visit(Visitor{scene}, v);
}

py::array bool_view(uint8_t* data, py::ssize_t n, py::handle owner) {
    static uint8_t dummy = 0;
    return py::array(py::dtype("bool"), {n}, {py::ssize_t(1)}, data ? data : &dummy, owner);
}

std::shared_ptr<py::object> hold(py::object fn) {
    return std::shared_ptr<py::object>(new py::object(std::move(fn)), [](py::object* o) {
        if (!Py_IsInitialized()) return;  // interpreter gone: leak rather than crash
        py::gil_scoped_acquire gil;
        delete o;
    });
}

py::capsule watched_owner(const std::shared_ptr<DataObject>& obj, const std::string& slot, std::shared_ptr<const void> storage) {
    struct Owner {
        std::shared_ptr<const void> storage;
        std::shared_ptr<void> watch;
    };
    auto* owner = new Owner{std::move(storage), nullptr};
    if (Scene* s = obj->scene()) owner->watch = s->recorder().watch(obj, slot);
    return py::capsule(owner, [](void* p) { delete static_cast<Owner*>(p); });
}

void set_property(DataObject& obj, const std::string& name, const Value& value) {
    alive(obj);
    if (Scene* s = obj.scene()) return s->set_property(obj.id(), name, value);
    set_object_property(obj, name, canonical_property(name, value));
}

// The hooks of obj's type. Types come with plug-ins, which load on first
// use: an object built in Python before any (TriangleMesh.from_arrays) loads them.
static TypeHooks hooks_of(const DataObject& obj) {
    if (!TypeRegistry::instance().has(obj.type_name())) py::module_::import("openflipper").attr("plugins").attr("ensure_loaded")();
    if (!TypeRegistry::instance().has(obj.type_name())) return {};
    return TypeRegistry::instance().get(obj.type_name()).hooks;
}

void set_array(DataObject& obj, const std::string& name, const NdArray& value) {
    alive(obj);
    if (Scene* s = obj.scene()) {
        py::gil_scoped_release nogil;
        return s->set_array(obj.id(), name, value);
    }
    TypeHooks hooks = hooks_of(obj);
    if (!hooks.assign_array) throw InvalidInput("objects of type " + obj.type_name() + " have no arrays that can be set");
    hooks.assign_array(obj, name, value);
    obj.bump_versions(UpdateType::All);
}

void announce(DataObject& obj, UpdateType what) {
    alive(obj);
    if (Scene* s = obj.scene()) {
        py::gil_scoped_release nogil;
        return s->announce(obj.id(), what);
    }
    TypeHooks hooks = hooks_of(obj);
    py::gil_scoped_release nogil;
    if (hooks.derive) hooks.derive(obj, what);
    obj.bump_versions(what);
}

std::string fs_path(const py::handle& path) {
    py::object os = py::module_::import("os");
    py::object b = os.attr("fsencode")(path);  // str (surrogate escapes), bytes or PathLike; TypeError otherwise
    std::string out = b.cast<std::string>();
    if (out.find('\0') != std::string::npos) throw InvalidInput("a path must not contain NUL characters");
    return out;
}

py::str fs_str(const std::string& path) {
    PyObject* s = PyUnicode_DecodeFSDefaultAndSize(path.data(), py::ssize_t(path.size()));
    if (!s) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(s);
}

}  // namespace of::py_bind

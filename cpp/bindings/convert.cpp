// Value <-> Python conversions and small shared helpers.
#include "openflipper/bindings/bindings.h"
#include "openflipper/core/scene.h"

namespace of::py_bind {

Value to_value(const py::handle& h) {
    if (h.is_none()) return std::monostate{};
    if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
    if (py::isinstance<DataObject>(h)) return ObjectRef{alive(h.cast<DataObject&>()).id()};
    if (py::isinstance<py::int_>(h)) return h.cast<int64_t>();
    if (py::isinstance<py::float_>(h)) return h.cast<double>();
    if (py::isinstance<py::str>(h)) return h.cast<std::string>();
    py::module_ np = py::module_::import("numpy");
    if (py::isinstance(h, np.attr("integer"))) return h.cast<int64_t>();
    if (py::isinstance(h, np.attr("floating"))) return h.cast<double>();
    if (py::isinstance<py::dict>(h)) {
        NumberDict d;
        for (auto [k, v] : h.cast<py::dict>()) d[py::str(k)] = v.cast<double>();
        return d;
    }
    if (py::isinstance<py::array>(h) || py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
        py::array a = np.attr("asarray")(h);
        if (a.ndim() != 1) throw py::type_error("lists passed to plug-in functions must be one-dimensional");
        if (a.size() == 0) return std::vector<int64_t>{};
        std::string kind(1, a.dtype().kind());
        if (kind == "i" || kind == "u" || kind == "b") return a.attr("astype")("int64").cast<std::vector<int64_t>>();
        if (kind == "f") return a.attr("astype")("float64").cast<std::vector<double>>();
        throw py::type_error("unsupported list element type for a plug-in argument");
    }
    throw py::type_error("cannot pass a " + std::string(py::str(py::type::handle_of(h).attr("__name__"))) + " to a plug-in function");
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
        py::object operator()(const NumberDict& d) const {
            py::dict out;
            for (auto& [k, x] : d) out[py::str(k)] = x;
            return out;
        }
    };
    return std::visit(Visitor{scene}, v);
}

py::array bool_view(uint8_t* data, py::ssize_t n, py::handle owner) {
    static uint8_t dummy = 0;
    return py::array(py::dtype("bool"), {n}, {py::ssize_t(1)}, data ? data : &dummy, owner);
}

std::string object_expr(const DataObject& obj) { return "scene.object(" + std::to_string(obj.id()) + ")"; }

void log_line(const DataObject& obj, const std::string& line) {
    if (obj.scene()) obj.scene()->script_log().append(line);
}

}  // namespace of::py_bind

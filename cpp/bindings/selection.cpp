// Selection bindings: picking and the metaphor kernels, as private
// functions the Python layer (openflipper.selection / view_selection) wraps.
#include "openflipper/bindings/bindings.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/selector.h"
#include "openflipper/selection/view_math.h"

namespace of::py_bind {

namespace {

sel::Mat4 to_mat4(const py::handle& h, const char* what) {
    py::array_t<double, py::array::c_style | py::array::forcecast> a = py::array::ensure(h);
    if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
        throw py::value_error(std::string(what) + " must be a 4x4 matrix (numpy array of shape (4, 4))");
    sel::Mat4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[size_t(c * 4 + r)] = a.at(r, c);  // numpy [row, col] -> column-major
    return m;
}

sel::ViewParams make_view(const py::handle& view, const py::handle& proj, int width, int height) {
    sel::ViewParams v;
    v.view = to_mat4(view, "view_matrix");
    v.projection = to_mat4(proj, "projection_matrix");
    v.width = width;
    v.height = height;
    return v;
}

py::object hit_dict(const sel::PickHit& h) {
    py::dict d;
    d["object"] = h.object;
    d["face"] = h.face;
    d["vertex"] = h.vertex;
    d["edge"] = h.edge;
    d["halfedge"] = h.halfedge;
    d["t"] = h.t;
    d["point"] = py::make_tuple(h.point[0], h.point[1], h.point[2]);
    d["barycentric"] = py::make_tuple(h.barycentric[0], h.barycentric[1], h.barycentric[2]);
    d["elements"] = h.elements;
    return d;
}

sel::SelectionRequest make_request(const std::string& metaphor, const std::string& primitive, const sel::ViewParams& v,
                                   const py::object& polygon, const py::object& point, const py::object& radius,
                                   const py::object& max_angle) {
    sel::SelectionRequest r;
    r.metaphor = metaphor;
    r.primitive = primitive;
    r.view = &v;
    if (!polygon.is_none()) {
        py::array_t<double, py::array::c_style | py::array::forcecast> a = py::array::ensure(polygon);
        if (!a || (a.size() > 0 && (a.ndim() != 2 || a.shape(1) != 2)))
            throw py::value_error("polygon must be a sequence of (x, y) pairs, shape (n, 2)");
        r.polygon.assign(a.data(), a.data() + a.size());
    }
    if (!point.is_none()) {
        auto p = point.cast<std::vector<double>>();
        if (p.size() != 2) throw py::value_error("point must be (x, y)");
        r.point = std::array<double, 2>{p[0], p[1]};
    }
    if (!radius.is_none()) r.radius = radius.cast<double>();
    if (!max_angle.is_none()) r.max_angle = max_angle.cast<double>();
    return r;
}

// The selection plug-in function that applies indices of a primitive:
// <mode>_<primitives> for the standard four, <mode>_elements (which also
// takes the primitive) for the primitives other types name.
std::string function_for(const std::string& mode, const std::string& primitive) {
    if (primitive == "vertex") return mode + "_vertices";
    if (primitive == "edge" || primitive == "halfedge" || primitive == "face") return mode + "_" + primitive + "s";
    return mode + "_elements";
}

// The function applying a value primitive's selection (Selector::value_function), if primitive is one.
std::optional<sel::Selector::ValueFunction> value_function(const DataObject& obj, const std::string& primitive) {
    auto& reg = sel::SelectorRegistry::instance();
    if (!reg.has(obj.type_name())) return std::nullopt;
    return reg.get(obj.type_name())->value_function(primitive);
}

}  // namespace

void bind_selection(py::module_& m) {
    m.def("_check_window_point", &sel::check_window_point, py::arg("x"), py::arg("y"),
          "Raises ValueError unless (x, y) is finite and within the range of any window.");
    m.def(
        "_pick",
        [](Scene& scene, py::object view, py::object proj, int width, int height, double x, double y) -> py::object {
            auto v = make_view(view, proj, width, height);
            std::optional<sel::PickHit> hit;
            {
                py::gil_scoped_release release;
                hit = sel::pick(scene, v, x, y);
            }
            return hit ? hit_dict(*hit) : py::none();
        },
        py::arg("scene"), py::arg("view_matrix"), py::arg("projection_matrix"), py::arg("width"), py::arg("height"),
        py::arg("x"), py::arg("y"), "Closest hit under window point (x, y) over the scene's visible objects, or None.");

    m.def(
        "_pick_object",
        [](DataObject& obj, py::object view, py::object proj, int width, int height, double x, double y) -> py::object {
            alive(obj);
            auto v = make_view(view, proj, width, height);
            std::optional<sel::PickHit> hit;
            {
                py::gil_scoped_release release;
                hit = sel::pick_object(obj, v, x, y);
            }
            return hit ? hit_dict(*hit) : py::none();
        },
        py::arg("obj"), py::arg("view_matrix"), py::arg("projection_matrix"), py::arg("width"), py::arg("height"),
        py::arg("x"), py::arg("y"), "The hit on one object under window point (x, y) (its selector's pick), or None.");

    m.def(
        "_compute_selection",
        [](DataObject& obj, const std::string& metaphor, const std::string& primitive, py::object view, py::object proj,
           int width, int height, py::object polygon, py::object point, py::object radius, py::object max_angle) {
            alive(obj);
            auto v = make_view(view, proj, width, height);
            sel::SelectionRequest r = make_request(metaphor, primitive, v, polygon, point, radius, max_angle);
            if (value_function(obj, primitive)) {
                NdArray values;
                {
                    py::gil_scoped_release release;
                    values = sel::compute_values(obj, r);
                }
                return py::array(from_array(values));
            }
            std::vector<int64_t> idx;
            {
                py::gil_scoped_release release;
                idx = sel::compute_selection(obj, r);
            }
            return py::array(py::array_t<int64_t>(py::ssize_t(idx.size()), idx.data()));
        },
        py::arg("obj"), py::arg("metaphor"), py::arg("primitive"), py::arg("view_matrix"), py::arg("projection_matrix"),
        py::arg("width"), py::arg("height"), py::arg("polygon") = py::none(), py::arg("point") = py::none(),
        py::arg("radius") = py::none(), py::arg("max_angle") = py::none(),
        "Indices (sorted int64) a metaphor chooses on obj; validates the request and changes nothing.");

    m.def(
        "_select",
        [](Scene& scene, DataObject& obj, const std::string& metaphor, const std::string& primitive, const std::string& mode,
           py::object view, py::object proj, int width, int height, py::object polygon, py::object point, py::object radius,
           py::object max_angle) {
            alive(obj);
            const std::string function = function_for(mode, primitive);
            auto v = make_view(view, proj, width, height);
            sel::SelectionRequest r = make_request(metaphor, primitive, v, polygon, point, radius, max_angle);
            NdArray chosen;
            if (auto vf = value_function(obj, primitive)) {  // recorded as the type's function, with the values
                {
                    py::gil_scoped_release release;
                    chosen = sel::compute_values(obj, r);
                    if (chosen.size() != 0)
                        FunctionRegistry::instance().call(scene, vf->plugin, vf->function, {},
                                                          Args{{"obj", ObjectRef{obj.id()}}, {"values", chosen}, {"mode", mode}});
                }
                return from_array(chosen);
            }
            {
                py::gil_scoped_release release;
                std::vector<int64_t> idx = sel::compute_selection(obj, r);
                chosen = NdArray::copy_of(idx.data(), {int64_t(idx.size())});
                if (!idx.empty()) {  // recorded as this call, with the indices (not the lasso)
                    Args args{{"obj", ObjectRef{obj.id()}}, {"indices", chosen}};
                    if (function.ends_with("_elements")) args["primitive"] = primitive;
                    FunctionRegistry::instance().call(scene, "selection", function, {}, args);
                }
            }
            return from_array(chosen);
        },
        py::arg("scene"), py::arg("obj"), py::arg("metaphor"), py::arg("primitive"), py::arg("mode"), py::arg("view_matrix"),
        py::arg("projection_matrix"), py::arg("width"), py::arg("height"), py::arg("polygon") = py::none(),
        py::arg("point") = py::none(), py::arg("radius") = py::none(), py::arg("max_angle") = py::none(),
        "Computes a metaphor's indices and applies them with the selection plug-in's <mode>_<primitives> function "
        "(<mode>_elements for other types' primitives; a value primitive's own function with the values) "
        "(recorded); returns the indices (read-only int64).");

    m.def(
        "_selectors",
        [] {
            py::dict out;
            auto& reg = sel::SelectorRegistry::instance();
            for (auto& t : reg.types()) {
                auto s = reg.get(t);
                py::dict prims;
                for (auto& p : s->primitives()) prims[py::str(p)] = s->metaphors(p);
                out[py::str(t)] = prims;
            }
            return out;
        },
        "{type name: {primitive: [metaphors]}} of the registered selectors.");
}

}  // namespace of::py_bind

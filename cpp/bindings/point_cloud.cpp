// Bindings of PointCloud: numpy views of positions, normals, colors, radii
// and the selection mask, in the vocabulary every type shares (README:
// points, n_vertices, selection.vertices).
#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/color_values.h"
#include "openflipper/bindings/mask_values.h"
#include "openflipper/core/finite_positions.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/point_cloud.h"
#include "openflipper/types/point_cloud_radii.h"

namespace of::py_bind {

namespace {

using FloatArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

template <class Array, class T = std::remove_reference_t<decltype(*std::declval<Array&>().data())>>
void assign_rows(Array& dst, py::array src, size_t n, size_t width, std::initializer_list<size_t> allowed, const char* what) {
    py::array_t<T, py::array::c_style | py::array::forcecast> a = src;
    const bool shape_ok = (a.ndim() == 1 && width == 1) || a.ndim() == 2;
    const size_t w = a.ndim() == 2 ? size_t(a.shape(1)) : 1;
    const bool width_ok = std::find(allowed.begin(), allowed.end(), w) != allowed.end();
    if (!shape_ok || !width_ok || size_t(a.shape(0)) != n)
        throw py::value_error(std::string(what) + " must have " + std::to_string(n) + " rows of width " + std::to_string(width) +
                              " (one per point), got " + (a.ndim() == 0 ? std::string("a scalar") : "shape " + std::string(py::str(src.attr("shape")))));
    dst.assign(n * width, T(1));
    for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < w; ++k) dst[i * width + k] = a.data()[i * w + k];
}

// pc.selection: the masks of a point cloud's primitives (its vertices).
struct PointCloudSelection {
    std::shared_ptr<PointCloudObject> obj;
};

}  // namespace

void bind_point_cloud(py::module_& m) {
    using PC = PointCloudObject;
    py::class_<PointCloudSelection>(m, "PointCloudSelection", "Selection masks of a point cloud as writable numpy bool views.")
        .def_property(
            "vertices",
            [](PointCloudSelection& s) {
                auto& o = alive(*s.obj);
                o.selection().resize(o.size());
                return bool_view(o.selection().data(), py::ssize_t(o.size()), watched_owner(s.obj, "selection.vertices", o.storage()));
            },
            [](PointCloudSelection& s, py::array values) {
                auto& o = alive(*s.obj);
                set_array(o, "selection.vertices", mask_values(values, o.size(), "selection.vertices"));  // recorded as the mask itself (encoded compactly)
            },
            "Writable (n,) bool view of the vertex (point) selection; writes through it and assigned masks are recorded.");
    py::class_<PC, DataObject, std::shared_ptr<PC>>(m, "PointCloud", "Points with optional normals, colors and radii.")
        .def(py::init<>())
        .def_static(
            "from_arrays",
            [](py::array P, py::object normals, py::object colors, py::object radii) {
                if (P.ndim() != 2 || P.shape(1) != 3) throw py::value_error("points must have shape (n, 3)");
                char kind = P.dtype().kind();
                if (kind != 'f' && kind != 'i' && kind != 'u') throw py::type_error("points must be a float array");
                auto pc = std::make_shared<PC>();
                FloatArray p = P;
                if (const std::string problem = positions_problem(p.data(), size_t(p.shape(0))); !problem.empty())
                    throw py::value_error("PointCloud.from_arrays: " + problem + "; positions must be finite");
                pc->positions().assign(p.data(), p.data() + p.size());
                size_t n = pc->size();
                pc->selection().assign(n, 0);
                if (!normals.is_none()) assign_rows(pc->normals(), normals, n, 3, {3}, "normals");
                if (!colors.is_none()) assign_rows(pc->colors(), color_values(colors, "colors"), n, 4, {3, 4}, "colors");
                if (!radii.is_none()) assign_rows(pc->radii(), radii, n, 1, {1}, "radii");
                return pc;
            },
            py::arg("points"), py::arg("normals") = py::none(), py::arg("colors") = py::none(), py::arg("radii") = py::none(),
            "Builds a point cloud (copies the data). colors: float in 0..1 or uint8 in 0..255 (divided by 255).")
        .def_property_readonly("n_vertices", [](PC& o) { return alive(o).size(); }, "Number of vertices (points).")
        .def_property_readonly("points", [](std::shared_ptr<PC> s) {
            auto& o = alive(*s);
            return view(o.positions().data(), {py::ssize_t(o.size()), 3}, watched_owner(s, "points", o.storage()));
        }, "Writable (n, 3) float64 view (no copy).")
        .def_property_readonly("normals", [](std::shared_ptr<PC> s) -> py::object {
            auto& o = alive(*s);
            if (!o.has_normals()) return py::none();
            return view(o.normals().data(), {py::ssize_t(o.size()), 3}, watched_owner(s, "normals", o.storage()));
        }, "Writable (n, 3) view or None.")
        .def_property_readonly("colors", [](std::shared_ptr<PC> s) -> py::object {
            auto& o = alive(*s);
            if (!o.has_colors()) return py::none();
            return view(o.colors().data(), {py::ssize_t(o.size()), 4}, watched_owner(s, "colors", o.storage()));
        }, "Writable (n, 4) float32 RGBA view or None.")
        .def_property_readonly("radii", [](std::shared_ptr<PC> s) -> py::object {
            auto& o = alive(*s);
            if (!o.has_radii()) return py::none();
            return view(o.radii().data(), {py::ssize_t(o.size())}, watched_owner(s, "radii", o.storage()));
        }, "Writable (n,) float32 view or None.")
        .def_property_readonly("selection", [](std::shared_ptr<PC> self) { alive(*self); return PointCloudSelection{self}; },
                               "The vertex selection mask (pc.selection.vertices), as meshes have theirs.")
        .def("set_points", [](PC& o, py::array P) {
            alive(o);
            PointBuffer p;
            assign_rows(p, P, o.size(), 3, {3}, "points");
            set_array(o, "points", NdArray::copy_of(p.data(), {int64_t(o.size()), 3}));
        }, py::arg("points"), "Copies (n, 3) positions in (recorded).")
        .def("info", [](PC& o) {
            alive(o);
            py::dict d;
            d["vertices"] = o.size();
            auto b = o.bounding_box();
            d["bbox"] = py::make_tuple(py::make_tuple(b.min[0], b.min[1], b.min[2]), py::make_tuple(b.max[0], b.max[1], b.max[2]));
            py::list attrs;
            if (o.has_normals()) attrs.append("normals");
            if (o.has_colors()) attrs.append("colors");
            if (o.has_radii()) attrs.append("radii");
            d["attributes"] = attrs;
            return d;
        }, "Point count, bbox and which attributes the cloud carries.")
        .def("estimate_radii", [](PC& o, int k) {
            alive(o);
            std::vector<float> r;
            {
                py::gil_scoped_release release;
                r = estimate_point_radii(o.positions().data(), o.size(), k);
            }
            return py::array_t<float>(py::ssize_t(r.size()), r.data());
        }, py::arg("k") = 8,
        "Splat radii from the k nearest neighbours: per point the distance to its k-th nearest other point (a new\n"
        "(n,) float32 array; the cloud is unchanged). The 'splats' renderer uses them when the cloud has no radii.\n"
        "ValueError for k < 1 or fewer than 2 points.");
    m.def("estimate_point_radii", [](py::array_t<double, py::array::c_style | py::array::forcecast> points, int k) {
        if (points.ndim() != 2 || points.shape(1) != 3) throw py::value_error("points must have shape (n, 3)");
        std::vector<float> r(size_t(points.shape(0)));
        {
            py::gil_scoped_release release;
            estimate_point_radii(points.data(), r.size(), k, r.data());
        }
        return py::array_t<float>(py::ssize_t(r.size()), r.data());
    }, py::arg("points"), py::arg("k") = 8,
    "Per point of an (n, 3) array the distance to its k-th nearest other point (float32, a k-d tree; see PointCloud.estimate_radii).");
}

}  // namespace of::py_bind

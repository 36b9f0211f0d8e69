// Bindings of BSplineCurve and BSplineSurface: constructors from numpy,
// numpy views of knots, control points, weights and selections (of the
// objects' own storage, kept alive by the view), and the kernels
// (evaluation, derivatives, closest points, arc length) with the GIL released.
#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/mask_values.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/bspline_basis.h"
#include "openflipper/types/bspline_codec.h"
#include "openflipper/types/bspline_tessellate.h"

namespace of::py_bind {

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Curve = BSplineCurveObject;
using Surface = BSplineSurfaceObject;

// A writable view of one of the object's arrays (slot of its type's arrays
// hook), keeping its block alive; the recorder watches it for writes.
template <class Obj, class Block, class T>
py::array slot_view(const std::shared_ptr<Obj>& obj, const std::string& slot, std::shared_ptr<Block> block, T* data,
                    std::vector<py::ssize_t> shape) {
    return view(data, std::move(shape), watched_owner(obj, slot, std::move(block)));
}

template <class Obj, class Block>
py::array mask_view(const std::shared_ptr<Obj>& obj, const std::string& part, std::shared_ptr<Block> block, std::vector<uint8_t>& mask,
                    std::vector<py::ssize_t> shape) {
    std::vector<py::ssize_t> strides(shape.size(), 1);
    for (size_t i = shape.size() - 1; i-- > 0;) strides[i] = strides[i + 1] * shape[i + 1];
    static uint8_t dummy = 0;
    return py::array(py::dtype("bool"), shape, strides, mask.empty() ? &dummy : mask.data(),
                     watched_owner(obj, "selection." + part, std::move(block)));
}

Doubles numbers(const py::object& o, const char* what) {
    py::array a = py::array::ensure(o);
    if (!a) throw py::type_error(std::string(what) + " must be an array of numbers");
    char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') throw py::type_error(std::string(what) + " must hold numbers, got dtype " + std::string(py::str(a.dtype())));
    return Doubles::ensure(a);
}

std::vector<double> flat(const Doubles& a) { return {a.data(), a.data() + a.size()}; }

// (n, 3) or (n, 2) points (z = 0).
std::vector<double> points_of(const py::object& o, const char* what, size_t& n) {
    Doubles a = numbers(o, what);
    if (a.ndim() != 2 || (a.shape(1) != 3 && a.shape(1) != 2))
        throw py::value_error(std::string(what) + " must have shape (n, 3) or (n, 2), got " + std::string(py::str(a.attr("shape"))));
    n = size_t(a.shape(0));
    const size_t w = size_t(a.shape(1));
    std::vector<double> out(n * 3, 0.0);
    for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < w; ++k) out[i * 3 + k] = a.data()[i * w + k];
    return out;
}

// Uniform clamped knots for n control points of degree p.
std::vector<double> clamped_uniform(size_t n, int p) {
    if (p < 1 || n < size_t(p) + 1) return {};  // the object's own check reports it
    std::vector<double> U(size_t(p) + 1, 0.0);
    const size_t inner = n - size_t(p) - 1;
    for (size_t i = 1; i <= inner; ++i) U.push_back(double(i) / double(inner + 1));
    U.insert(U.end(), size_t(p) + 1, 1.0);
    return U;
}

// Parameters (a contiguous float64 array, no copy when the input is one)
// and the shape the result takes before its trailing axes.
struct Params {
    Doubles array;
    std::span<const double> t;
    std::vector<py::ssize_t> shape;
};
Params params_of(const py::object& o, const char* what) {
    Params p;
    p.array = numbers(o, what);
    p.t = {p.array.data(), size_t(p.array.size())};
    p.shape.assign(p.array.shape(), p.array.shape() + p.array.ndim());
    return p;
}

py::array shaped(std::vector<double>&& data, std::vector<py::ssize_t> shape) {
    py::array_t<double> out(shape);
    std::copy(data.begin(), data.end(), out.mutable_data());
    return out;
}

template <class... Extra>
std::vector<py::ssize_t> with(std::vector<py::ssize_t> shape, Extra... extra) {
    (shape.push_back(py::ssize_t(extra)), ...);
    return shape;
}

NdArray doubles_array(const std::vector<double>& v, std::vector<int64_t> shape) { return NdArray::copy_of(v.data(), std::move(shape)); }

// Assigns a mask (recorded as the mask itself, compactly encoded).
void set_mask(DataObject& o, size_t n, const py::object& values, const std::string& part) {
    set_array(o, "selection." + part, mask_values(values, n, "selection." + part));
}

struct CurveSelectionView {
    std::shared_ptr<Curve> obj;
};
struct SurfaceSelectionView {
    std::shared_ptr<Surface> obj;
};

std::pair<int, int> degree_pair(const py::object& d) {
    if (py::isinstance<py::int_>(d)) return {d.cast<int>(), d.cast<int>()};
    auto v = d.cast<std::vector<int>>();
    if (v.size() != 2) throw py::value_error("degree must be an int or a pair (degree_u, degree_v)");
    return {v[0], v[1]};
}

void bind_curve(py::module_& m) {
    py::class_<CurveSelectionView>(m, "BSplineCurveSelection", "Selected control points and knots (writable bool views) and points on the curve (parameters).")
        .def_property(
            "control_points", [](CurveSelectionView& s) { auto& o = alive(*s.obj); return mask_view(s.obj, "control_points", o.shared_selection(), o.selection().control_points, {py::ssize_t(o.curve().size())}); },
            [](CurveSelectionView& s, py::object v) { set_mask(alive(*s.obj), s.obj->curve().size(), v, "control_points"); })
        .def_property(
            "knots", [](CurveSelectionView& s) { auto& o = alive(*s.obj); return mask_view(s.obj, "knots", o.shared_selection(), o.selection().knots, {py::ssize_t(o.curve().knots.size())}); },
            [](CurveSelectionView& s, py::object v) { set_mask(alive(*s.obj), s.obj->curve().knots.size(), v, "knots"); })
        .def_property(
            "parameters",
            [](CurveSelectionView& s) {
                auto p = alive(*s.obj).selection().parameters;
                return shaped(std::move(p), {py::ssize_t(s.obj->selection().parameters.size())});
            },
            [](CurveSelectionView& s, py::object v) {
                std::vector<double> t = flat(numbers(v, "parameters"));
                set_array(alive(*s.obj), "selection.parameters", doubles_array(t, {int64_t(t.size())}));
            },
            "Parameters of the selected points on the curve, (k,) float64 (a copy; assign to change: recorded).");

    py::class_<Curve, DataObject, std::shared_ptr<Curve>>(m, "BSplineCurve", "A B-spline or NURBS curve in 3D.")
        .def(py::init([](int degree, py::object control_points, py::object knots, py::object weights) {
                 BSplineCurve c;
                 size_t n = 0;
                 c.degree = degree;
                 c.points = points_of(control_points, "control_points", n);
                 c.knots = knots.is_none() ? clamped_uniform(n, degree) : flat(numbers(knots, "knots"));
                 if (knots.is_none() && c.knots.empty()) bspline::check_knots(c.knots, degree, n, "knots");
                 if (!weights.is_none()) c.weights = flat(numbers(weights, "weights"));
                 return std::make_shared<Curve>(std::move(c));
             }),
             py::kw_only(), py::arg("degree") = 3, py::arg("control_points"), py::arg("knots") = py::none(), py::arg("weights") = py::none(),
             "Builds a curve (copies the arrays). control_points (n, 3) or (n, 2); knots: n + degree + 1 non-decreasing "
             "values (default: clamped uniform on [0, 1]); weights: n positive values (NURBS) or None. Raises ValueError "
             "naming what is wrong.")
        .def_property_readonly("degree", [](Curve& o) { return alive(o).curve().degree; })
        .def_property_readonly("n_control_points", [](Curve& o) { return alive(o).curve().size(); })
        .def_property_readonly("n_knots", [](Curve& o) { return alive(o).curve().knots.size(); })
        .def_property_readonly("is_rational", [](Curve& o) { return alive(o).curve().rational(); })
        .def_property_readonly("is_clamped", [](Curve& o) { return bspline::is_clamped(alive(o).curve().knots, o.curve().degree); })
        .def_property_readonly("domain", [](Curve& o) { return alive(o).curve().domain(); }, "(start, end) of the parameter domain.")
        .def_property_readonly("control_points", [](std::shared_ptr<Curve> s) {
            auto& o = alive(*s);
            return slot_view(s, "control_points", o.shared_curve(), o.mutable_curve().points.data(), {py::ssize_t(o.curve().size()), 3});
        }, "Writable (n, 3) float64 view (no copy); writes are recorded; call update(Update.GEOMETRY) to announce them.")
        .def_property_readonly("knots", [](std::shared_ptr<Curve> s) {
            auto& o = alive(*s);
            return slot_view(s, "knots", o.shared_curve(), o.mutable_curve().knots.data(), {py::ssize_t(o.curve().knots.size())});
        }, "Writable (n + p + 1,) float64 view; kernels check it stays non-decreasing.")
        .def_property_readonly("weights", [](std::shared_ptr<Curve> s) -> py::object {
            auto& o = alive(*s);
            if (!o.curve().rational()) return py::none();
            return slot_view(s, "weights", o.shared_curve(), o.mutable_curve().weights.data(), {py::ssize_t(o.curve().size())});
        }, "Writable (n,) view of the weights, or None for a polynomial curve.")
        .def_property_readonly("selection", [](std::shared_ptr<Curve> s) { alive(*s); return CurveSelectionView{s}; })
        .def("set_control_points", [](Curve& o, py::object P) {
            size_t n = 0;
            std::vector<double> points = points_of(P, "control_points", n);
            if (n != alive(o).curve().size()) throw py::value_error("control_points must keep the count " + std::to_string(o.curve().size()));
            set_array(o, "control_points", doubles_array(points, {int64_t(n), 3}));
        }, py::arg("control_points"), "Copies (n, 3) control points in (same count; recorded).")
        .def("set_knots", [](Curve& o, py::object U) {
            std::vector<double> knots = flat(numbers(U, "knots"));
            set_array(o, "knots", doubles_array(knots, {int64_t(knots.size())}));
        }, py::arg("knots"), "Replaces the knot vector (same length; validated; recorded).")
        .def("set_weights", [](Curve& o, py::object w) {
            std::vector<double> weights = w.is_none() ? std::vector<double>{} : flat(numbers(w, "weights"));
            set_array(o, "weights", doubles_array(weights, {int64_t(weights.size())}));
        }, py::arg("weights"), "Sets the weights (n positive values) or None for a polynomial curve (recorded).")
        .def("evaluate", [](Curve& o, py::object t) {
            Params p = params_of(t, "t");
            py::array_t<double> out(with(p.shape, 3));
            double* dst = out.mutable_data();
            { py::gil_scoped_release nogil; evaluate(alive(o).curve(), p.t, dst); }
            return out;
        }, py::arg("t"), "Points at parameters t (any shape) -> t.shape + (3,). Parameters outside the domain raise ValueError.")
        .def("derivatives", [](Curve& o, py::object t, int order) {
            if (order < 0) throw py::value_error("order must be >= 0");
            Params p = params_of(t, "t");
            py::array_t<double> out(with(p.shape, order + 1, 3));
            double* dst = out.mutable_data();
            { py::gil_scoped_release nogil; derivatives(alive(o).curve(), p.t, order, dst); }
            return out;
        }, py::arg("t"), py::arg("order") = 1, "[C, C', ..., C^(order)] at t -> t.shape + (order + 1, 3).")
        .def("closest_point", [](Curve& o, py::object points) {
            size_t n = 0;
            std::vector<double> q = points_of(points, "points", n), t(n), out(n * 3);
            { py::gil_scoped_release nogil; closest_points(alive(o).curve(), q, t.data(), out.data()); }
            return py::make_tuple(shaped(std::move(t), {py::ssize_t(n)}), shaped(std::move(out), {py::ssize_t(n), 3}));
        }, py::arg("points"), "For (m, 3) points: (parameters (m,), nearest curve points (m, 3)), by Newton from a dense start.")
        .def("arc_length", [](Curve& o, py::object t0, py::object t1, double tolerance) {
            auto [a, b] = alive(o).curve().domain();
            double lo = t0.is_none() ? a : t0.cast<double>(), hi = t1.is_none() ? b : t1.cast<double>();
            py::gil_scoped_release nogil;
            return arc_length(o.curve(), lo, hi, tolerance);
        }, py::arg("t0") = py::none(), py::arg("t1") = py::none(), py::arg("tolerance") = 1e-12,
           "Length between t0 and t1 (default: the whole domain), adaptive Gauss-Legendre.")
        .def("sample_parameters", [](Curve& o, double tolerance) {
            auto t = curve_parameters(alive(o).curve(), tolerance);
            return shaped(std::move(t), {py::ssize_t(t.size())});
        }, py::arg("tolerance"), "Parameters whose polyline stays within tolerance of the curve (all knots included).")
        .def("info", [](Curve& o) { return from_value(bspline_info(alive(o)), nullptr); },
             "Degree, counts, spans, rational, clamped, domain and length.")
        .def("copy", [](Curve& o) { return std::shared_ptr<DataObject>(alive(o).clone()); }, "A deep copy, not in a scene.");
}

void bind_surface(py::module_& m) {
    py::class_<SurfaceSelectionView>(m, "BSplineSurfaceSelection", "Selected control points and knots (writable bool views) and points on the surface ((u, v) parameters).")
        .def_property(
            "control_points", [](SurfaceSelectionView& s) { auto& o = alive(*s.obj); return mask_view(s.obj, "control_points", o.shared_selection(), o.selection().control_points, {py::ssize_t(o.surface().n_u), py::ssize_t(o.surface().n_v)}); },
            [](SurfaceSelectionView& s, py::object v) { set_mask(alive(*s.obj), s.obj->surface().size(), v, "control_points"); })
        .def_property(
            "knots_u", [](SurfaceSelectionView& s) { auto& o = alive(*s.obj); return mask_view(s.obj, "knots_u", o.shared_selection(), o.selection().knots_u, {py::ssize_t(o.surface().knots_u.size())}); },
            [](SurfaceSelectionView& s, py::object v) { set_mask(alive(*s.obj), s.obj->surface().knots_u.size(), v, "knots_u"); })
        .def_property(
            "knots_v", [](SurfaceSelectionView& s) { auto& o = alive(*s.obj); return mask_view(s.obj, "knots_v", o.shared_selection(), o.selection().knots_v, {py::ssize_t(o.surface().knots_v.size())}); },
            [](SurfaceSelectionView& s, py::object v) { set_mask(alive(*s.obj), s.obj->surface().knots_v.size(), v, "knots_v"); })
        .def_property(
            "parameters",
            [](SurfaceSelectionView& s) {
                auto p = alive(*s.obj).selection().parameters;
                py::ssize_t k = py::ssize_t(p.size() / 2);
                return shaped(std::move(p), {k, 2});
            },
            [](SurfaceSelectionView& s, py::object v) {
                Doubles a = numbers(v, "parameters");
                if (!(a.ndim() == 2 && a.shape(1) == 2) && a.size() != 0) throw py::value_error("parameters must have shape (k, 2)");
                std::vector<double> t = flat(a);
                set_array(alive(*s.obj), "selection.parameters", doubles_array(t, {int64_t(t.size() / 2), 2}));
            },
            "(u, v) of the selected points on the surface, (k, 2) float64 (a copy; assign to change: recorded).");

    py::class_<Surface, DataObject, std::shared_ptr<Surface>>(m, "BSplineSurface", "A tensor-product B-spline or NURBS surface.")
        .def(py::init([](py::object degree, py::object control_points, py::object knots, py::object weights) {
                 BSplineSurface s;
                 std::tie(s.degree_u, s.degree_v) = degree_pair(degree);
                 Doubles P = numbers(control_points, "control_points");
                 if (P.ndim() != 3 || P.shape(2) != 3) throw py::value_error("control_points must have shape (n_u, n_v, 3)");
                 s.n_u = size_t(P.shape(0)), s.n_v = size_t(P.shape(1));
                 s.points = flat(P);
                 if (knots.is_none()) {
                     s.knots_u = clamped_uniform(s.n_u, s.degree_u), s.knots_v = clamped_uniform(s.n_v, s.degree_v);
                 } else {
                     auto kv = knots.cast<py::sequence>();
                     if (kv.size() != 2) throw py::value_error("knots must be a pair (knots_u, knots_v)");
                     s.knots_u = flat(numbers(kv[0], "knots_u")), s.knots_v = flat(numbers(kv[1], "knots_v"));
                 }
                 if (!weights.is_none()) {
                     Doubles w = numbers(weights, "weights");
                     if (w.size() != py::ssize_t(s.size())) throw py::value_error("weights must have shape (n_u, n_v)");
                     s.weights = flat(w);
                 }
                 return std::make_shared<Surface>(std::move(s));
             }),
             py::kw_only(), py::arg("degree") = 3, py::arg("control_points"), py::arg("knots") = py::none(), py::arg("weights") = py::none(),
             "Builds a surface (copies the arrays). degree: int or (degree_u, degree_v); control_points (n_u, n_v, 3); "
             "knots: (knots_u, knots_v) (default: clamped uniform); weights (n_u, n_v) positive or None.")
        .def_property_readonly("degree", [](Surface& o) { return py::make_tuple(alive(o).surface().degree_u, o.surface().degree_v); })
        .def_property_readonly("n_control_points", [](Surface& o) { return alive(o).surface().size(); })
        .def_property_readonly("control_net_shape", [](Surface& o) { return py::make_tuple(alive(o).surface().n_u, o.surface().n_v); })
        .def_property_readonly("is_rational", [](Surface& o) { return alive(o).surface().rational(); })
        .def_property_readonly("domain_u", [](Surface& o) { return alive(o).surface().domain_u(); })
        .def_property_readonly("domain_v", [](Surface& o) { return alive(o).surface().domain_v(); })
        .def_property_readonly("control_points", [](std::shared_ptr<Surface> s) {
            auto& o = alive(*s);
            return slot_view(s, "control_points", o.shared_surface(), o.mutable_surface().points.data(), {py::ssize_t(o.surface().n_u), py::ssize_t(o.surface().n_v), 3});
        }, "Writable (n_u, n_v, 3) float64 view (no copy).")
        .def_property_readonly("knots_u", [](std::shared_ptr<Surface> s) {
            auto& o = alive(*s);
            return slot_view(s, "knots_u", o.shared_surface(), o.mutable_surface().knots_u.data(), {py::ssize_t(o.surface().knots_u.size())});
        })
        .def_property_readonly("knots_v", [](std::shared_ptr<Surface> s) {
            auto& o = alive(*s);
            return slot_view(s, "knots_v", o.shared_surface(), o.mutable_surface().knots_v.data(), {py::ssize_t(o.surface().knots_v.size())});
        })
        .def_property_readonly("weights", [](std::shared_ptr<Surface> s) -> py::object {
            auto& o = alive(*s);
            if (!o.surface().rational()) return py::none();
            return slot_view(s, "weights", o.shared_surface(), o.mutable_surface().weights.data(), {py::ssize_t(o.surface().n_u), py::ssize_t(o.surface().n_v)});
        }, "Writable (n_u, n_v) view of the weights, or None.")
        .def_property_readonly("selection", [](std::shared_ptr<Surface> s) { alive(*s); return SurfaceSelectionView{s}; })
        .def("set_control_points", [](Surface& o, py::object P) {
            const BSplineSurface& g = alive(o).surface();
            Doubles a = numbers(P, "control_points");
            if (a.ndim() != 3 || size_t(a.shape(0)) != g.n_u || size_t(a.shape(1)) != g.n_v || a.shape(2) != 3)
                throw py::value_error("control_points must have shape (" + std::to_string(g.n_u) + ", " + std::to_string(g.n_v) + ", 3)");
            set_array(o, "control_points", doubles_array(flat(a), {int64_t(g.n_u), int64_t(g.n_v), 3}));
        }, py::arg("control_points"), "Copies (n_u, n_v, 3) control points in (recorded).")
        .def("set_weights", [](Surface& o, py::object w) {
            const BSplineSurface& g = alive(o).surface();
            if (w.is_none()) return set_array(o, "weights", doubles_array({}, {0}));
            Doubles a = numbers(w, "weights");
            if (a.size() != py::ssize_t(g.size())) throw py::value_error("weights must have shape (" + std::to_string(g.n_u) + ", " + std::to_string(g.n_v) + ")");
            set_array(o, "weights", doubles_array(flat(a), {int64_t(g.n_u), int64_t(g.n_v)}));
        }, py::arg("weights"), "Sets the (n_u, n_v) weights, or None for a polynomial surface (recorded).")
        .def("evaluate", [](Surface& o, py::object u, py::object v) {
            Params pu = params_of(u, "u"), pv = params_of(v, "v");
            if (pu.shape != pv.shape) throw py::value_error("u and v must have the same shape");
            py::array_t<double> out(with(pu.shape, 3));
            double* dst = out.mutable_data();
            { py::gil_scoped_release nogil; evaluate(alive(o).surface(), pu.t, pv.t, dst); }
            return out;
        }, py::arg("u"), py::arg("v"), "Points at (u, v) pairs of one shape -> shape + (3,).")
        .def("evaluate_grid", [](Surface& o, py::object u, py::object v) {
            Params pu = params_of(u, "u"), pv = params_of(v, "v");
            py::array_t<double> out(std::vector<py::ssize_t>{py::ssize_t(pu.t.size()), py::ssize_t(pv.t.size()), 3});
            double* dst = out.mutable_data();
            { py::gil_scoped_release nogil; evaluate_grid(alive(o).surface(), pu.t, pv.t, dst); }
            return out;
        }, py::arg("u"), py::arg("v"), "Points on the grid u x v -> (len(u), len(v), 3), in parallel.")
        .def("derivatives", [](Surface& o, py::object u, py::object v, int order) {
            Params pu = params_of(u, "u"), pv = params_of(v, "v");
            if (pu.shape != pv.shape) throw py::value_error("u and v must have the same shape");
            if (order < 0) throw py::value_error("order must be >= 0");
            py::array_t<double> out(with(pu.shape, order + 1, order + 1, 3));
            double* dst = out.mutable_data();
            { py::gil_scoped_release nogil; derivatives(alive(o).surface(), pu.t, pv.t, order, dst); }
            return out;
        }, py::arg("u"), py::arg("v"), py::arg("order") = 1, "d^(k+l)S / du^k dv^l -> shape + (order + 1, order + 1, 3), [..., k, l, :].")
        .def("normals", [](Surface& o, py::object u, py::object v) {
            Params pu = params_of(u, "u"), pv = params_of(v, "v");
            if (pu.shape != pv.shape) throw py::value_error("u and v must have the same shape");
            py::array_t<double> out(with(pu.shape, 3));
            double* dst = out.mutable_data();
            { py::gil_scoped_release nogil; normals(alive(o).surface(), pu.t, pv.t, dst); }
            return out;
        }, py::arg("u"), py::arg("v"), "Unit normals S_u x S_v (collapsed edges: a point just inside).")
        .def("closest_point", [](Surface& o, py::object points) {
            size_t n = 0;
            std::vector<double> q = points_of(points, "points", n), uv(n * 2), out(n * 3);
            { py::gil_scoped_release nogil; closest_points(alive(o).surface(), q, uv.data(), out.data()); }
            return py::make_tuple(shaped(std::move(uv), {py::ssize_t(n), 2}), shaped(std::move(out), {py::ssize_t(n), 3}));
        }, py::arg("points"), "For (m, 3) points: ((u, v) (m, 2), nearest surface points (m, 3)).")
        .def("sample_parameters", [](Surface& o, double tolerance) {
            auto [u, v] = surface_parameters(alive(o).surface(), tolerance);
            py::ssize_t nu = py::ssize_t(u.size()), nv = py::ssize_t(v.size());
            return py::make_tuple(shaped(std::move(u), {nu}), shaped(std::move(v), {nv}));
        }, py::arg("tolerance"), "(u, v) parameter grids whose triangles stay within tolerance of the surface.")
        .def("info", [](Surface& o) { return from_value(bspline_info(alive(o)), nullptr); }, "Degrees, counts, spans, rational, clamped, domains.")
        .def("copy", [](Surface& o) { return std::shared_ptr<DataObject>(alive(o).clone()); }, "A deep copy, not in a scene.");
}

}  // namespace

void bind_bspline(py::module_& m) {
    bind_curve(m);
    bind_surface(m);
}

}  // namespace of::py_bind

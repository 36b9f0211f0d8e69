// bspline: operations on B-spline curves and surfaces through the function
// registry (so they are logged and, where they change an object, undoable):
// knot insertion, refinement, degree elevation, moving a control point,
// surface to TriangleMesh at a tolerance, least-squares curve fit, and
// the selection of points by parameter (parameter_selection.h).
// Interfaces: Algorithm. Batch: yes.
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/progress.h"
#include "openflipper/core/scene.h"
#include "openflipper/plugins/bspline/curve_fit.h"
#include "openflipper/plugins/bspline/parameter_selection.h"
#include "openflipper/types/bspline_edit.h"
#include "openflipper/types/bspline_objects.h"
#include "openflipper/types/bspline_tessellate.h"
#include "openflipper/types/mesh_build.h"

namespace {

using namespace of;


DataObject& spline_arg(FunctionCall& c, const std::string& fn) {
    DataObject& o = c.get_object("obj");
    if (!as_bspline_curve(&o) && !as_bspline_surface(&o))
        throw InvalidInput("bspline." + fn + ": 'obj' must be a BSplineCurve or BSplineSurface, got a " + o.type_name());
    return o;
}

// The directions a surface operation applies to; curves have only u.
std::vector<int> directions(FunctionCall& c, const DataObject& o, const std::string& fn) {
    const std::string& d = c.get_string("direction");
    if (as_bspline_curve(&o)) {
        if (d == "v") throw InvalidInput("bspline." + fn + ": a curve has no direction 'v'");
        return {0};
    }
    if (d == "both") return {0, 1};
    return {d == "v" ? 1 : 0};
}

// Runs edit on a clone of the spline's geometry; undoable, obj untouched on errors.
template <class CurveEdit, class SurfaceEdit>
Value change(FunctionCall& c, DataObject& o, const std::string& fn, CurveEdit&& on_curve, SurfaceEdit&& on_surface) {
    c.scene.backups().apply(o, "bspline." + fn, UpdateType::Geometry | UpdateType::Topology, [&](DataObject& work) {
        if (auto* curve = as_bspline_curve(&work)) curve->set_curve(on_curve(curve->curve()));
        else if (auto* surf = as_bspline_surface(&work)) surf->set_surface(on_surface(surf->surface()));
    });
    return ObjectRef{o.id()};
}

Value insert_knot_fn(FunctionCall& c) {
    DataObject& o = spline_arg(c, "insert_knot");
    const double u = c.get_double("u");
    const int times = int(c.get_int("times"));
    const int dir = directions(c, o, "insert_knot").front();
    if (c.get_string("direction") == "both") throw InvalidInput("bspline.insert_knot: direction must be 'u' or 'v'");
    return change(
        c, o, "insert_knot", [&](const BSplineCurve& g) { return insert_knot(g, u, times); },
        [&](const BSplineSurface& g) { return insert_knot(g, dir, u, times); });
}

std::vector<double> knots_arg(FunctionCall& c) {
    if (!c.has("knots")) return {};
    return std::get<std::vector<double>>(c.args.at("knots"));
}

Value refine_fn(FunctionCall& c) {
    DataObject& o = spline_arg(c, "refine");
    const bool by_segments = c.has("segments");
    const std::vector<double> knots = knots_arg(c);
    if (by_segments == c.has("knots")) throw InvalidInput("bspline.refine: give either knots or segments");
    const int segments = by_segments ? int(c.get_int("segments")) : 0;
    const auto dirs = directions(c, o, "refine");
    auto values = [&](const std::vector<double>& U, int p) { return by_segments ? uniform_refinement(U, p, segments) : knots; };
    return change(
        c, o, "refine", [&](const BSplineCurve& g) { return refine(g, values(g.knots, g.degree)); },
        [&](const BSplineSurface& g) {
            BSplineSurface s = g;
            for (int d : dirs) s = refine(s, d, d == 0 ? values(s.knots_u, s.degree_u) : values(s.knots_v, s.degree_v));
            return s;
        });
}

Value elevate_fn(FunctionCall& c) {
    DataObject& o = spline_arg(c, "elevate_degree");
    const int times = int(c.get_int("times"));
    const auto dirs = directions(c, o, "elevate_degree");
    return change(
        c, o, "elevate_degree", [&](const BSplineCurve& g) { return elevate_degree(g, times); },
        [&](const BSplineSurface& g) {
            BSplineSurface s = g;
            for (int d : dirs) s = elevate_degree(s, d, times);
            return s;
        });
}

Value move_fn(FunctionCall& c) {
    DataObject& o = spline_arg(c, "move_control_point");
    const int64_t index = c.get_int("index");
    const auto& pos = std::get<std::vector<double>>(c.args.at("position"));
    if (pos.size() != 3) throw InvalidInput("bspline.move_control_point: position must be 3 numbers, got " + std::to_string(pos.size()));
    const bool relative = c.get_bool("relative");
    const bool has_weight = c.has("weight");
    const double weight = has_weight ? c.get_double("weight") : 0;
    auto move = [&](auto g, size_t n) {
        if (index < 0 || size_t(index) >= n)
            throw InvalidInput("bspline.move_control_point: index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
        for (size_t k = 0; k < 3; ++k) g.points[size_t(index) * 3 + k] = pos[k] + (relative ? g.points[size_t(index) * 3 + k] : 0.0);
        if (has_weight) {
            if (!g.rational()) g.weights.assign(n, 1.0);
            g.weights[size_t(index)] = weight;
        }
        return g;
    };
    c.scene.backups().apply(o, "bspline.move_control_point", UpdateType::Geometry, [&](DataObject& work) {
        if (auto* curve = as_bspline_curve(&work)) curve->set_curve(move(curve->curve(), curve->curve().size()));
        else if (auto* surf = as_bspline_surface(&work)) surf->set_surface(move(surf->surface(), surf->surface().size()));
    });
    return ObjectRef{o.id()};
}

double diagonal(const BoundingBox& b) {
    if (!b.valid) return 0;
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (b.max[size_t(k)] - b.min[size_t(k)]) * (b.max[size_t(k)] - b.min[size_t(k)]);
    return std::sqrt(s);
}

Value to_mesh_fn(FunctionCall& c) {
    DataObject& o = c.get_object("obj");
    std::vector<const BSplineSurfaceObject*> surfaces;
    if (auto* s = as_bspline_surface(&o)) surfaces.push_back(s);
    else if (o.type_name() == "Group")
        for (ObjectId id : c.scene.children(o.id()))
            if (auto* child = as_bspline_surface(&c.scene.object(id))) surfaces.push_back(child);
    if (surfaces.empty())
        throw InvalidInput("bspline.to_mesh: 'obj' must be a BSplineSurface or a Group holding some, got a " + o.type_name() +
                           (o.type_name() == "Group" ? " without surfaces" : ""));
    BoundingBox box;
    for (auto* s : surfaces) box.extend(s->bounding_box());
    double tol = c.has("tolerance") ? c.get_double("tolerance") : 1e-3 * diagonal(box);
    if (!(tol > 0)) throw InvalidInput("bspline.to_mesh: tolerance must be positive (the surfaces' control points coincide?)");
    MeshArrays all;
    for (size_t i = 0; i < surfaces.size(); ++i) {
        c.progress.check_cancel();
        c.progress.report(double(i) / double(surfaces.size()), "surface " + std::to_string(i + 1) + " of " + std::to_string(surfaces.size()));
        append_welded(all, tessellate(surfaces[i]->surface(), tol));
    }
    auto mesh = build_triangle_mesh(all);
    mesh->set_name(c.has("result_name") ? c.get_string("result_name") : (o.name().empty() ? o.type_name() : o.name()) + " mesh");
    mesh->set_transform(o.transform());
    return ObjectRef{c.scene.add(std::move(mesh))};
}

Value fit_fn(FunctionCall& c) {
    const NdArray& a = std::get<NdArray>(c.args.at("points"));
    if (a.shape.size() != 2 || a.shape[1] != 3) throw InvalidInput("bspline.fit_curve: points must have shape (m, 3), got " + a.describe());
    std::vector<double> pts(a.size());
    if (a.dtype == DType::Float64) pts.assign(a.values<double>().begin(), a.values<double>().end());
    else if (a.dtype == DType::Float32) pts.assign(a.values<float>().begin(), a.values<float>().end());
    else throw InvalidInput("bspline.fit_curve: points must be float32 or float64, got " + a.describe());
    auto curve = std::make_unique<BSplineCurveObject>(fit_curve(pts, int(c.get_int("degree")), int(c.get_int("count"))));
    curve->set_name(c.get_string("result_name"));
    return ObjectRef{c.scene.add(std::move(curve))};
}

FunctionSpec spec(const char* name, const char* doc, std::vector<ParamSpec> params, std::function<Value(FunctionCall&)> fn) {
    FunctionSpec f;
    f.plugin = "bspline";
    f.name = name;
    f.doc = doc;
    f.params = std::move(params);
    f.fn = std::move(fn);
    return f;
}

ParamSpec direction(const char* fallback) {
    return param("direction", ValueType::String, "surfaces: the parameter direction ('both' where allowed)", std::string(fallback))
        .one_of({"u", "v", "both"});
}

void init(PluginContext& ctx) {
    ctx.info().description = "B-spline operations: knot insertion, refinement, degree elevation, editing, tessellation, fitting";
    ctx.info().interfaces = {"Algorithm"};
    ctx.add_function(spec("insert_knot", "Inserts the knot u `times` times (Boehm); the shape is unchanged. Returns the object. Undoable.",
                          {required_param("obj", ValueType::Object, "curve or surface"),
                           required_param("u", ValueType::Double, "the knot value (inside the domain)"),
                           param("times", ValueType::Int, "how often (multiplicity stays <= degree)", int64_t(1)).range(1, 31),
                           direction("u")},
                          insert_knot_fn));
    ctx.add_function(spec("refine",
                          "Inserts the given knots, or splits every knot span into `segments` equal parts; the shape is unchanged. "
                          "Returns the object. Undoable.",
                          {required_param("obj", ValueType::Object, "curve or surface"),
                           param("knots", ValueType::DoubleList, "knot values to insert"),
                           param("segments", ValueType::Int, "split each span into this many").range(1, 1024), direction("both")},
                          refine_fn));
    ctx.add_function(spec("elevate_degree",
                          "Raises the degree by `times` (P&T A5.9; unclamped knot vectors are clamped first); the shape is unchanged. "
                          "Returns the object. Undoable.",
                          {required_param("obj", ValueType::Object, "curve or surface"),
                           param("times", ValueType::Int, "degree increase", int64_t(1)).range(1, 30), direction("both")},
                          elevate_fn));
    ctx.add_function(spec("move_control_point",
                          "Moves one control point (surfaces: index = i * n_v + j) to `position`, or by it when relative; "
                          "optionally sets its weight (making the spline rational). Returns the object. Undoable.",
                          {required_param("obj", ValueType::Object, "curve or surface"),
                           required_param("index", ValueType::Int, "control point index"),
                           required_param("position", ValueType::DoubleList, "x, y, z"),
                           param("relative", ValueType::Bool, "add position to the current one", false),
                           param("weight", ValueType::Double, "new weight (> 0)")},
                          move_fn));
    FunctionSpec mesh = spec("to_mesh",
                             "Tessellates a surface (or every surface of a Group, joined where their samples coincide) into a new "
                             "TriangleMesh whose bilinear cells stay within `tolerance` of the surface (estimated from second "
                             "derivatives); normals from the derivatives. Returns the mesh.",
                             {required_param("obj", ValueType::Object, "BSplineSurface or Group of them"),
                              param("tolerance", ValueType::Double, "max deviation (default: 1e-3 of the bounding box diagonal)"),
                              param("result_name", ValueType::String, "name of the mesh (default: the object's name + ' mesh')")},
                             to_mesh_fn);
    mesh.long_running = true;
    ctx.add_function(std::move(mesh));
    ctx.add_function(spec("fit_curve",
                          "Least-squares B-spline curve through points (P&T 9.4.1: chord-length parameters, averaged knots, end "
                          "points interpolated). Adds and returns the curve.",
                          {required_param("points", ValueType::Array, "(m, 3) points in order"),
                           param("degree", ValueType::Int, "degree", int64_t(3)).range(1, 31),
                           param("count", ValueType::Int, "number of control points (> degree, <= m)", int64_t(10)).at_least(2),
                           param("result_name", ValueType::String, "name of the new curve", std::string("fit"))},
                          fit_fn));
    ctx.add_function(spec("select_parameters",
                          "Selects, deselects or toggles points on a curve or surface by parameter (selection.parameters; "
                          "curves: (k,) values, surfaces: (k, 2) (u, v) pairs, inside the domain). Returns the count given. Undoable.",
                          {required_param("obj", ValueType::Object, "curve or surface"),
                           required_param("values", ValueType::Array, "parameters: (k,) or (k, 2) float64"),
                           param("mode", ValueType::String, "select, deselect or toggle", std::string("select"))
                               .one_of({"select", "deselect", "toggle"})},
                          bspline_ops::select_parameters));
}

}  // namespace

OF_PLUGIN(init)

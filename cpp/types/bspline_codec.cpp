#include "openflipper/types/bspline_codec.h"

#include <algorithm>

#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_basis.h"

namespace of {

namespace {

int64_t spans(const std::vector<double>& U, int p) {
    int64_t n = 0;
    for (size_t k = size_t(p); k + size_t(p) + 1 < U.size(); ++k) n += U[k + 1] > U[k];
    return n;
}

NdArray array_of(const std::vector<double>& v, std::vector<int64_t> shape) { return NdArray::copy_of(v.data(), std::move(shape)); }

std::vector<double> doubles(const EncodedObject& e, const std::string& name, bool required = true) {
    auto it = e.arrays.find(name);
    if (it == e.arrays.end()) {
        if (required) throw InvalidInput(e.type + ": the array '" + name + "' is missing");
        return {};
    }
    if (it->second.dtype != DType::Float64 && it->second.dtype != DType::Float32 && it->second.dtype != DType::Int64 &&
        it->second.dtype != DType::Int32)
        throw InvalidInput(e.type + ": '" + name + "' must be numbers, got " + it->second.describe());
    std::vector<double> out(it->second.size());
    switch (it->second.dtype) {
        case DType::Float64: out.assign(it->second.values<double>().begin(), it->second.values<double>().end()); break;
        case DType::Float32: out.assign(it->second.values<float>().begin(), it->second.values<float>().end()); break;
        case DType::Int64: out.assign(it->second.values<int64_t>().begin(), it->second.values<int64_t>().end()); break;
        default: out.assign(it->second.values<int32_t>().begin(), it->second.values<int32_t>().end()); break;
    }
    return out;
}

const std::vector<int64_t>& shape_of(const EncodedObject& e, const std::string& name) { return e.arrays.at(name).shape; }

int degree_attr(const EncodedObject& e, const std::string& name) {
    auto it = e.attributes.find(name);
    if (it == e.attributes.end()) throw InvalidInput(e.type + ": the attribute '" + name + "' is missing");
    if (auto* i = std::get_if<int64_t>(&it->second)) return int(*i);
    throw InvalidInput(e.type + ": '" + name + "' must be an int");
}

template <class T>
ArraySlot slot(const std::string& name, T* data, std::vector<int64_t> shape, UpdateType update) {
    ArraySlot s;
    s.name = name;
    s.data = data;
    s.dtype = dtype_of<T>();
    s.shape = std::move(shape);
    s.update = update;
    return s;
}

ArraySlot mask_slot(const std::string& name, std::vector<uint8_t>& m) {
    ArraySlot s = slot(name, m.data(), {int64_t(m.size())}, UpdateType::Selection);
    s.dtype = DType::Bool;
    return s;
}

void copy_into(std::vector<double>& dst, const NdArray& a, const std::string& name) {
    auto v = a.values<double>();
    if (v.size() != dst.size()) throw InvalidInput(name + ": expected " + std::to_string(dst.size()) + " values, got " + a.describe());
    dst.assign(v.begin(), v.end());
}

void copy_mask(std::vector<uint8_t>& dst, const NdArray& a, const std::string& name) {
    if (a.dtype != DType::Bool || a.size() != dst.size())
        throw InvalidInput(name + ": expected a bool mask of " + std::to_string(dst.size()) + ", got " + a.describe());
    auto v = a.values<bool>();
    for (size_t i = 0; i < dst.size(); ++i) dst[i] = v[i] ? 1 : 0;
}

bool any(const std::vector<uint8_t>& m) { return std::find(m.begin(), m.end(), uint8_t(1)) != m.end(); }

NdArray mask_array(const std::vector<uint8_t>& m, std::vector<int64_t> shape) {
    NdArray a = NdArray::copy_of(m.data(), std::move(shape));
    a.dtype = DType::Bool;  // 0/1 bytes, as numpy's bool
    return a;
}

// The selection travels with the object when any of it is set, so an added
// object replays with the selection it had.
void encode_selection(EncodedObject& e, const std::vector<std::pair<std::string, const std::vector<uint8_t>*>>& masks,
                      const std::vector<double>& parameters, int64_t parameter_width) {
    for (auto& [name, m] : masks)
        if (any(*m)) e.arrays["selection." + name] = mask_array(*m, {int64_t(m->size())});
    if (!parameters.empty())
        e.arrays["selection.parameters"] =
            parameter_width == 1 ? array_of(parameters, {int64_t(parameters.size())})
                                 : array_of(parameters, {int64_t(parameters.size()) / parameter_width, parameter_width});
}

void decode_selection(DataObject& obj, const EncodedObject& e) {
    for (auto& [name, a] : e.arrays)
        if (name.starts_with("selection.")) assign_bspline_array(obj, name, a);
}

// Selected points on the curve (width 1: t) or surface (width 2: u, v), checked against the domains.
std::vector<double> parameters_of(const NdArray& a, const std::string& type, int64_t width,
                                  const std::vector<std::pair<double, double>>& domains) {
    const bool shape_ok = a.size() == 0 || (width == 1 ? a.shape.size() == 1 : a.shape.size() == 2 && a.shape[1] == width);
    if (!shape_ok || (a.dtype != DType::Float64 && a.size() != 0))
        throw InvalidInput(type + ": selection.parameters must be float64 of shape " + (width == 1 ? "(k,)" : "(k, 2)") + ", got " +
                           a.describe());
    std::vector<double> t(a.size());
    if (a.size()) t.assign(a.values<double>().begin(), a.values<double>().end());
    static const char* const kNames[] = {"u", "v"};
    for (size_t i = 0; i < t.size(); ++i)
        t[i] = bspline::checked_parameter(t[i], domains[i % domains.size()], width == 1 ? "parameter" : kNames[i % 2]);
    return t;
}

// Weights: n positive values (rational), or none (an empty array: polynomial).
void set_weights(std::vector<double>& w, size_t n, const NdArray& a, const std::string& type) {
    if (a.size() == 0) return w.clear();
    w.assign(n, 1.0);
    copy_into(w, a, type + " weights");
}

}  // namespace

ValueDict bspline_info(const DataObject& obj) {
    ValueDict d;
    if (auto* c = as_bspline_curve(&obj)) {
        const BSplineCurve& g = c->curve();
        auto [a, b] = g.domain();
        d["degree"] = int64_t(g.degree);
        d["control_points"] = int64_t(g.size());
        d["knots"] = int64_t(g.knots.size());
        d["spans"] = spans(g.knots, g.degree);
        d["rational"] = g.rational();
        d["clamped"] = bspline::is_clamped(g.knots, g.degree);
        d["domain_start"] = a;
        d["domain_end"] = b;
        d["length"] = arc_length(g, a, b, 1e-10);
        return d;
    }
    auto* s = as_bspline_surface(&obj);
    if (!s) throw InvalidInput("bspline_info: a " + obj.type_name() + " is not a B-spline");
    const BSplineSurface& g = s->surface();
    d["degree_u"] = int64_t(g.degree_u);
    d["degree_v"] = int64_t(g.degree_v);
    d["control_points"] = int64_t(g.size());
    d["control_points_u"] = int64_t(g.n_u);
    d["control_points_v"] = int64_t(g.n_v);
    d["knots_u"] = int64_t(g.knots_u.size());
    d["knots_v"] = int64_t(g.knots_v.size());
    d["spans_u"] = spans(g.knots_u, g.degree_u);
    d["spans_v"] = spans(g.knots_v, g.degree_v);
    d["rational"] = g.rational();
    d["clamped_u"] = bspline::is_clamped(g.knots_u, g.degree_u);
    d["clamped_v"] = bspline::is_clamped(g.knots_v, g.degree_v);
    d["domain_u_start"] = g.domain_u().first;
    d["domain_u_end"] = g.domain_u().second;
    d["domain_v_start"] = g.domain_v().first;
    d["domain_v_end"] = g.domain_v().second;
    return d;
}

EncodedObject encode_bspline(const DataObject& obj) {
    EncodedObject e;
    e.type = obj.type_name();
    if (auto* c = as_bspline_curve(&obj)) {
        const BSplineCurve& g = c->curve();
        e.attributes["degree"] = int64_t(g.degree);
        e.arrays["knots"] = array_of(g.knots, {int64_t(g.knots.size())});
        e.arrays["control_points"] = array_of(g.points, {int64_t(g.size()), 3});
        if (g.rational()) e.arrays["weights"] = array_of(g.weights, {int64_t(g.size())});
        const CurveSelection& sel = c->selection();
        encode_selection(e, {{"control_points", &sel.control_points}, {"knots", &sel.knots}}, sel.parameters, 1);
        return e;
    }
    auto* s = as_bspline_surface(&obj);
    if (!s) throw InvalidInput("encode_bspline: a " + obj.type_name() + " is not a B-spline");
    const BSplineSurface& g = s->surface();
    e.attributes["degree_u"] = int64_t(g.degree_u);
    e.attributes["degree_v"] = int64_t(g.degree_v);
    e.arrays["knots_u"] = array_of(g.knots_u, {int64_t(g.knots_u.size())});
    e.arrays["knots_v"] = array_of(g.knots_v, {int64_t(g.knots_v.size())});
    e.arrays["control_points"] = array_of(g.points, {int64_t(g.n_u), int64_t(g.n_v), 3});
    if (g.rational()) e.arrays["weights"] = array_of(g.weights, {int64_t(g.n_u), int64_t(g.n_v)});
    const SurfaceSelection& sel = s->selection();
    encode_selection(e, {{"control_points", &sel.control_points}, {"knots_u", &sel.knots_u}, {"knots_v", &sel.knots_v}},
                     sel.parameters, 2);
    return e;
}

std::unique_ptr<DataObject> decode_bspline(const EncodedObject& e) {
    if (e.type == BSplineCurveObject::kTypeName) {
        BSplineCurve c;
        c.degree = degree_attr(e, "degree");
        c.knots = doubles(e, "knots");
        c.points = doubles(e, "control_points");
        auto& shape = shape_of(e, "control_points");
        if (shape.size() != 2 || shape[1] != 3) throw InvalidInput("BSplineCurve: control_points must have shape (n, 3)");
        c.weights = doubles(e, "weights", false);
        auto obj = std::make_unique<BSplineCurveObject>(std::move(c));
        decode_selection(*obj, e);
        return obj;
    }
    if (e.type != BSplineSurfaceObject::kTypeName) throw InvalidInput("decode_bspline: '" + e.type + "' is not a B-spline type");
    BSplineSurface s;
    s.degree_u = degree_attr(e, "degree_u");
    s.degree_v = degree_attr(e, "degree_v");
    s.knots_u = doubles(e, "knots_u");
    s.knots_v = doubles(e, "knots_v");
    s.points = doubles(e, "control_points");
    auto& shape = shape_of(e, "control_points");
    if (shape.size() != 3 || shape[2] != 3) throw InvalidInput("BSplineSurface: control_points must have shape (n_u, n_v, 3)");
    s.n_u = size_t(shape[0]), s.n_v = size_t(shape[1]);
    s.weights = doubles(e, "weights", false);
    auto obj = std::make_unique<BSplineSurfaceObject>(std::move(s));
    decode_selection(*obj, e);
    return obj;
}

std::vector<ArraySlot> bspline_arrays(DataObject& obj) {
    if (auto* c = as_bspline_curve(&obj)) {
        BSplineCurve& g = c->mutable_curve();
        std::vector<ArraySlot> out = {slot("control_points", g.points.data(), {int64_t(g.size()), 3}, UpdateType::Geometry),
                                      slot("knots", g.knots.data(), {int64_t(g.knots.size())}, UpdateType::Geometry)};
        if (g.rational()) out.push_back(slot("weights", g.weights.data(), {int64_t(g.size())}, UpdateType::Geometry));
        out.push_back(mask_slot("selection.control_points", c->selection().control_points));
        out.push_back(mask_slot("selection.knots", c->selection().knots));
        return out;
    }
    auto* s = as_bspline_surface(&obj);
    if (!s) throw InvalidInput("bspline_arrays: a " + obj.type_name() + " is not a B-spline");
    BSplineSurface& g = s->mutable_surface();
    std::vector<ArraySlot> out = {slot("control_points", g.points.data(), {int64_t(g.n_u), int64_t(g.n_v), 3}, UpdateType::Geometry),
                                  slot("knots_u", g.knots_u.data(), {int64_t(g.knots_u.size())}, UpdateType::Geometry),
                                  slot("knots_v", g.knots_v.data(), {int64_t(g.knots_v.size())}, UpdateType::Geometry)};
    if (g.rational()) out.push_back(slot("weights", g.weights.data(), {int64_t(g.n_u), int64_t(g.n_v)}, UpdateType::Geometry));
    out.push_back(mask_slot("selection.control_points", s->selection().control_points));
    out.push_back(mask_slot("selection.knots_u", s->selection().knots_u));
    out.push_back(mask_slot("selection.knots_v", s->selection().knots_v));
    return out;
}

void assign_bspline_array(DataObject& obj, const std::string& name, const NdArray& a) {
    if (auto* c = as_bspline_curve(&obj)) {
        if (name == "selection.control_points") return copy_mask(c->selection().control_points, a, name);
        if (name == "selection.knots") return copy_mask(c->selection().knots, a, name);
        if (name == "selection.parameters") {
            c->selection().parameters = parameters_of(a, "BSplineCurve", 1, {c->curve().domain()});
            return;
        }
        BSplineCurve g = c->curve();
        if (name == "control_points") copy_into(g.points, a, name);
        else if (name == "knots") copy_into(g.knots, a, name);
        else if (name == "weights") set_weights(g.weights, g.size(), a, "BSplineCurve");
        else throw InvalidInput("BSplineCurve has no array '" + name + "'");
        c->set_curve(std::move(g));
        return;
    }
    auto* s = as_bspline_surface(&obj);
    if (!s) throw InvalidInput("assign_bspline_array: a " + obj.type_name() + " is not a B-spline");
    if (name == "selection.control_points") return copy_mask(s->selection().control_points, a, name);
    if (name == "selection.knots_u") return copy_mask(s->selection().knots_u, a, name);
    if (name == "selection.knots_v") return copy_mask(s->selection().knots_v, a, name);
    if (name == "selection.parameters") {
        s->selection().parameters = parameters_of(a, "BSplineSurface", 2, {s->surface().domain_u(), s->surface().domain_v()});
        return;
    }
    BSplineSurface g = s->surface();
    if (name == "control_points") copy_into(g.points, a, name);
    else if (name == "knots_u") copy_into(g.knots_u, a, name);
    else if (name == "knots_v") copy_into(g.knots_v, a, name);
    else if (name == "weights") set_weights(g.weights, g.size(), a, "BSplineSurface");
    else throw InvalidInput("BSplineSurface has no array '" + name + "'");
    s->set_surface(std::move(g));
}

}  // namespace of

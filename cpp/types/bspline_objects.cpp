#include "openflipper/types/bspline_objects.h"

#include <algorithm>

#include "openflipper/core/errors.h"

namespace of {

namespace {

BoundingBox box_of(const std::vector<double>& pts) {
    BoundingBox b;
    for (size_t i = 0; i + 2 < pts.size(); i += 3) b.extend(&pts[i]);
    return b;
}

// Copies src into dst's own arrays when every count matches (views stay
// valid and see the change); otherwise gives dst a new block.
void copy_into(std::vector<double>& dst, const std::vector<double>& src) { std::copy(src.begin(), src.end(), dst.begin()); }

void assign_curve(std::shared_ptr<BSplineCurve>& dst, const BSplineCurve& src) {
    BSplineCurve& d = *dst;
    if (d.knots.size() != src.knots.size() || d.points.size() != src.points.size() || d.weights.size() != src.weights.size()) {
        dst = std::make_shared<BSplineCurve>(src);
        return;
    }
    d.degree = src.degree;
    copy_into(d.knots, src.knots), copy_into(d.points, src.points), copy_into(d.weights, src.weights);
}

void assign_surface(std::shared_ptr<BSplineSurface>& dst, const BSplineSurface& src) {
    BSplineSurface& d = *dst;
    if (d.knots_u.size() != src.knots_u.size() || d.knots_v.size() != src.knots_v.size() || d.points.size() != src.points.size() ||
        d.weights.size() != src.weights.size() || d.n_u != src.n_u) {
        dst = std::make_shared<BSplineSurface>(src);
        return;
    }
    d.degree_u = src.degree_u, d.degree_v = src.degree_v, d.n_u = src.n_u, d.n_v = src.n_v;
    copy_into(d.knots_u, src.knots_u), copy_into(d.knots_v, src.knots_v);
    copy_into(d.points, src.points), copy_into(d.weights, src.weights);
}

bool fits(const std::vector<uint8_t>& mask, size_t n) { return mask.size() == n; }

}  // namespace

BSplineCurveObject::BSplineCurveObject(const BSplineCurve& c) : DataObject(kTypeName) { set_curve(c); }

void BSplineCurveObject::set_curve(const BSplineCurve& c) {
    c.validate();
    assign_curve(curve_, c);
    fit_selection();
}

void BSplineCurveObject::fit_selection() {
    const CurveSelection& s = *selection_;
    if (!fits(s.control_points, curve_->size()) || !fits(s.knots, curve_->knots.size())) {
        auto fresh = std::make_shared<CurveSelection>();
        fresh->control_points.assign(curve_->size(), 0);
        fresh->knots.assign(curve_->knots.size(), 0);
        fresh->parameters = s.parameters;
        selection_ = std::move(fresh);
    }
    if (!curve_->knots.empty()) {
        const auto domain = curve_->domain();
        const double a = domain.first, b = domain.second;  // a lambda captures them (clang 14: not a structured binding)
        std::erase_if(selection_->parameters, [&](double t) { return t < a || t > b; });
    }
}

BoundingBox BSplineCurveObject::bounding_box() const { return box_of(curve_->points); }

std::unique_ptr<DataObject> BSplineCurveObject::clone() const {
    auto c = std::make_unique<BSplineCurveObject>();
    copy_base_into(*c);
    c->curve_ = std::make_shared<BSplineCurve>(*curve_);
    c->selection_ = std::make_shared<CurveSelection>(*selection_);
    return c;
}

void BSplineCurveObject::assign_data(const DataObject& src) {
    const auto* o = as_bspline_curve(&src);
    if (!o) throw InvalidInput("cannot assign a " + src.type_name() + " to a BSplineCurve");
    assign_curve(curve_, *o->curve_);
    const CurveSelection& s = *o->selection_;
    if (fits(selection_->control_points, s.control_points.size()) && fits(selection_->knots, s.knots.size())) {
        std::copy(s.control_points.begin(), s.control_points.end(), selection_->control_points.begin());
        std::copy(s.knots.begin(), s.knots.end(), selection_->knots.begin());
        selection_->parameters = s.parameters;
    } else {
        selection_ = std::make_shared<CurveSelection>(s);
    }
}

size_t BSplineCurveObject::data_bytes() const {
    const auto& g = *curve_;
    const auto& s = *selection_;
    return sizeof(*this) + (g.knots.size() + g.points.size() + g.weights.size() + s.parameters.size()) * sizeof(double) +
           s.control_points.size() + s.knots.size();
}

BSplineSurfaceObject::BSplineSurfaceObject(const BSplineSurface& s) : DataObject(kTypeName) { set_surface(s); }

void BSplineSurfaceObject::set_surface(const BSplineSurface& s) {
    s.validate();
    assign_surface(surface_, s);
    fit_selection();
}

void BSplineSurfaceObject::fit_selection() {
    const SurfaceSelection& s = *selection_;
    const BSplineSurface& g = *surface_;
    if (!fits(s.control_points, g.size()) || !fits(s.knots_u, g.knots_u.size()) || !fits(s.knots_v, g.knots_v.size())) {
        auto fresh = std::make_shared<SurfaceSelection>();
        fresh->control_points.assign(g.size(), 0);
        fresh->knots_u.assign(g.knots_u.size(), 0);
        fresh->knots_v.assign(g.knots_v.size(), 0);
        fresh->parameters = s.parameters;
        selection_ = std::move(fresh);
    }
    if (selection_->parameters.size() % 2) selection_->parameters.clear();
}

BoundingBox BSplineSurfaceObject::bounding_box() const { return box_of(surface_->points); }

std::unique_ptr<DataObject> BSplineSurfaceObject::clone() const {
    auto c = std::make_unique<BSplineSurfaceObject>();
    copy_base_into(*c);
    c->surface_ = std::make_shared<BSplineSurface>(*surface_);
    c->selection_ = std::make_shared<SurfaceSelection>(*selection_);
    return c;
}

void BSplineSurfaceObject::assign_data(const DataObject& src) {
    const auto* o = as_bspline_surface(&src);
    if (!o) throw InvalidInput("cannot assign a " + src.type_name() + " to a BSplineSurface");
    assign_surface(surface_, *o->surface_);
    const SurfaceSelection& s = *o->selection_;
    SurfaceSelection& d = *selection_;
    if (fits(d.control_points, s.control_points.size()) && fits(d.knots_u, s.knots_u.size()) && fits(d.knots_v, s.knots_v.size())) {
        std::copy(s.control_points.begin(), s.control_points.end(), d.control_points.begin());
        std::copy(s.knots_u.begin(), s.knots_u.end(), d.knots_u.begin());
        std::copy(s.knots_v.begin(), s.knots_v.end(), d.knots_v.begin());
        d.parameters = s.parameters;
    } else {
        selection_ = std::make_shared<SurfaceSelection>(s);
    }
}

size_t BSplineSurfaceObject::data_bytes() const {
    const auto& g = *surface_;
    const auto& s = *selection_;
    return sizeof(*this) +
           (g.knots_u.size() + g.knots_v.size() + g.points.size() + g.weights.size() + s.parameters.size()) * sizeof(double) +
           s.control_points.size() + s.knots_u.size() + s.knots_v.size();
}

BSplineCurveObject* as_bspline_curve(DataObject* obj) { return dynamic_cast<BSplineCurveObject*>(obj); }
const BSplineCurveObject* as_bspline_curve(const DataObject* obj) { return dynamic_cast<const BSplineCurveObject*>(obj); }
BSplineSurfaceObject* as_bspline_surface(DataObject* obj) { return dynamic_cast<BSplineSurfaceObject*>(obj); }
const BSplineSurfaceObject* as_bspline_surface(const DataObject* obj) { return dynamic_cast<const BSplineSurfaceObject*>(obj); }

}  // namespace of

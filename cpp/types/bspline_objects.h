#pragma once
// The scene objects of B-splines: BSplineCurve and BSplineSurface, each a
// DataObject around its geometry (bspline_curve.h, bspline_surface.h) with
// its selection: control points and knots (masks), and points picked on
// the curve or surface kept as their parameters. The types are registered
// by the type_bspline plug-in; their operations live in the bspline plug-in.
//
// Geometry and selection live in shared blocks so numpy views can keep
// them alive: a change that keeps the counts (moving control points, its
// undo) writes into the same arrays; one that changes them (knot
// insertion, degree elevation) gives the object new blocks, and views
// taken before keep the old ones.
#include <cstdint>
#include <memory>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/types/bspline_curve.h"
#include "openflipper/types/bspline_surface.h"

namespace of {

struct CurveSelection {
    std::vector<uint8_t> control_points;  // one per control point
    std::vector<uint8_t> knots;           // one per knot
    std::vector<double> parameters;       // points picked on the curve, by parameter
};

struct SurfaceSelection {
    std::vector<uint8_t> control_points;  // n_u n_v, row-major
    std::vector<uint8_t> knots_u, knots_v;
    std::vector<double> parameters;       // (u, v) pairs
};

class BSplineCurveObject : public DataObject {
public:
    static constexpr const char* kTypeName = "BSplineCurve";
    BSplineCurveObject() : DataObject(kTypeName) {}
    explicit BSplineCurveObject(const BSplineCurve& c);  // validates (InvalidInput)

    const BSplineCurve& curve() const { return *curve_; }
    // Replaces the geometry (validated first: on InvalidInput nothing
    // changes). Selections that no longer fit the counts are cleared.
    void set_curve(const BSplineCurve& c);
    // Direct access for numpy views and changes that keep counts.
    BSplineCurve& mutable_curve() { return *curve_; }
    std::shared_ptr<BSplineCurve> shared_curve() const { return curve_; }  // keeps a view's arrays alive

    CurveSelection& selection() { return *selection_; }
    const CurveSelection& selection() const { return *selection_; }
    std::shared_ptr<CurveSelection> shared_selection() const { return selection_; }

    BoundingBox bounding_box() const override;  // of the control points (holds the curve)
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
    size_t data_bytes() const override;

private:
    void fit_selection();
    std::shared_ptr<BSplineCurve> curve_ = std::make_shared<BSplineCurve>();
    std::shared_ptr<CurveSelection> selection_ = std::make_shared<CurveSelection>();
};

class BSplineSurfaceObject : public DataObject {
public:
    static constexpr const char* kTypeName = "BSplineSurface";
    BSplineSurfaceObject() : DataObject(kTypeName) {}
    explicit BSplineSurfaceObject(const BSplineSurface& s);  // validates (InvalidInput)

    const BSplineSurface& surface() const { return *surface_; }
    void set_surface(const BSplineSurface& s);  // as BSplineCurveObject::set_curve
    BSplineSurface& mutable_surface() { return *surface_; }
    std::shared_ptr<BSplineSurface> shared_surface() const { return surface_; }

    SurfaceSelection& selection() { return *selection_; }
    const SurfaceSelection& selection() const { return *selection_; }
    std::shared_ptr<SurfaceSelection> shared_selection() const { return selection_; }

    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
    size_t data_bytes() const override;

private:
    void fit_selection();
    std::shared_ptr<BSplineSurface> surface_ = std::make_shared<BSplineSurface>();
    std::shared_ptr<SurfaceSelection> selection_ = std::make_shared<SurfaceSelection>();
};

BSplineCurveObject* as_bspline_curve(DataObject* obj);
const BSplineCurveObject* as_bspline_curve(const DataObject* obj);
BSplineSurfaceObject* as_bspline_surface(DataObject* obj);
const BSplineSurfaceObject* as_bspline_surface(const DataObject* obj);

}  // namespace of

#pragma once
// A selector for ArrayObject types (types defined in Python among them),
// driven by arrays the type names. Each primitive type is either the rows
// of a positions array (a polyline's vertices: "points") or the rows of an
// index array into them (its segments: "segments", two point indices per
// row; a row of three or more is a polygon), with a bool mask array of its
// selection. A primitive's representative point is its position or the
// centroid of its row's points.
//
// Metaphors: "toggle" (the primitive drawn nearest the click, within
// kArrayPickRadiusPx pixels: a point's projection, a segment's projected
// line, a polygon's projected area; front-most on ties), "volume_lasso"
// (representatives inside the polygon), "surface_lasso" (those of them
// that no triangle of the type's occluder primitive hides; a type without
// one has nothing to hide behind: the volume lasso), "sphere"
// (representatives within the radius of the picked point).
#include <memory>
#include <string>
#include <vector>

#include "openflipper/selection/selector.h"

namespace of::sel {

constexpr double kArrayPickRadiusPx = 4.0;

struct ArrayPrimitive {
    std::string name;       // "vertex", "segment"
    std::string positions;  // (n, 3) float64 array
    std::string elements;   // (m, k) integer rows of point indices; empty: one primitive per point
    std::string mask;       // (count,) bool array: the primitive's selection
};

// occluder: the name of a primitive whose rows are triangles (k = 3) hiding
// what lies behind them from the surface lasso, or empty. Throws
// InvalidInput for a primitive without name, positions or mask, a repeated
// name, or an occluder that is not one of the primitives.
std::shared_ptr<const Selector> array_selector(std::vector<ArrayPrimitive> primitives, std::string occluder = "");

// The kernel of the toggle pick above, for any drawn elements: of `count`
// rows of `width` indices into `points` (n_points * 3 doubles; width 0: the
// points themselves; 2: segments; 3 or more: polygons), the one drawn
// nearest window point (x, y) under mvp (projection * view * model),
// within kArrayPickRadiusPx pixels, front-most on ties. Precondition: every
// index < n_points.
struct DrawnHit {
    int64_t index = -1;  // the row, -1 for none
    double d2 = 0;       // squared pixels from (x, y)
    double w = 0;        // clip w there
    Vec3 point{0, 0, 0}; // object space
};
DrawnHit nearest_drawn(const double* points, size_t n_points, const uint32_t* rows, size_t width, size_t count, const Mat4& mvp,
                       const ViewParams& view, double x, double y);

}  // namespace of::sel

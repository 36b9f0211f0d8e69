#pragma once
// B-spline curves and surfaces in JSON (extension .json), three dialects:
//
// - native, written and read back exactly (numbers in shortest round-trip form):
//     {"format": "openflipper.bspline", "version": 1, "type": "BSplineCurve",
//      "name": "c", "degree": 3, "knots": [...], "control_points": [[x, y, z], ...],
//      "weights": [...]}                                  (weights optional)
//     {"format": "openflipper.bspline", "version": 1, "type": "BSplineSurface",
//      "name": "s", "degree_u": 3, "degree_v": 2, "knots_u": [...], "knots_v": [...],
//      "control_points": [[[x, y, z], ...], ...],        (n_u rows of n_v points)
//      "weights": [[...], ...]}                           (optional, n_u x n_v)
//   A file may instead hold {"format": ..., "version": 1, "objects": [...]}: a Group.
// - sibl (Sandia's bspline JSON): "class": "curve" | "surface", "degree_t"
//   (and "degree_u"), "knot_vector_t" (and "knot_vector_u"), "coefficients"
//   (2D points get z = 0).
// - geomdl (exchange.export_json): {"shape": {"type": "curve" | "surface",
//   "data": [...]}}; several shapes become a Group.
//
// Errors are FileFormatError naming the file and the JSON path ("/knots/3")
// or byte of the problem.
#include <memory>
#include <string>

#include "openflipper/core/data_object.h"

namespace of::io {

std::unique_ptr<DataObject> read_bspline_json(const std::string& path);
std::unique_ptr<DataObject> parse_bspline_json(const std::string& text, const std::string& path);  // for fuzzing
void write_bspline_json(const DataObject& obj, const std::string& path);
std::string bspline_json_text(const DataObject& obj);

}  // namespace of::io

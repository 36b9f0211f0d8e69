#pragma once
// The B-spline objects as the type hooks see them: info (counts and
// measures), encode/decode (named arrays + degree attributes, exact), and
// the arrays Python may write through views. The type_bspline plug-in
// registers these; the native JSON file format writes the encoded form.
//
// Encoded arrays: BSplineCurve "knots" (m), "control_points" (n, 3),
// optional "weights" (n), attribute "degree"; BSplineSurface "knots_u",
// "knots_v", "control_points" (n_u, n_v, 3), optional "weights" (n_u, n_v),
// attributes "degree_u", "degree_v". The selection, where any is set:
// "selection.control_points", "selection.knots" (curves) or
// "selection.knots_u"/"selection.knots_v" (surfaces), bool masks, and
// "selection.parameters", (k,) or (k, 2) float64.
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/type_registry.h"
#include "openflipper/types/bspline_objects.h"

namespace of {

ValueDict bspline_info(const DataObject& obj);  // either type
EncodedObject encode_bspline(const DataObject& obj);
// Validates as the constructors do (InvalidInput naming the array).
std::unique_ptr<DataObject> decode_bspline(const EncodedObject& e);

std::vector<ArraySlot> bspline_arrays(DataObject& obj);
// Replaces one array (a slot, or "selection.parameters"; knots and weights
// must stay valid: on InvalidInput nothing changes). "weights" may also be
// set on a polynomial spline (making it rational) or emptied (making it
// polynomial).
void assign_bspline_array(DataObject& obj, const std::string& name, const NdArray& a);

}  // namespace of

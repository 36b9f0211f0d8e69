#pragma once
// The properties every DataObject has, by name: name, visible, target,
// source, base_color, opacity, line_color, line_width,
// transform, texture, the render state and the helper nodes shown. One table for the bindings'
// setters, the recorder's "set" commands and their replay, so a value is
// checked the same way wherever it comes from.
//
// Values (what get returns and a "set" command records):
//   name        str (UTF-8 text)          visible, target, source   bool
//   base_color  list[float] of 4 in 0..1 (r, g, b, a), or None
//   transform   float64 array (4, 4), row-major, finite
//   texture     uint8 array (H, W, 4), row 0 at the top, or None
//   point_size  float in (0, 256] pixels, or None (inherited)
//   depth_test, backface_culling   bool, or None (inherited)
//   show_bounding_box, show_coordsys   bool
#include <string>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/core/value.h"

namespace of {

const std::vector<std::string>& object_property_names();
bool is_object_property(const std::string& name);

Value get_object_property(const DataObject& obj, const std::string& name);
// Converts v to the property's form (3 color components get alpha 1, a
// (H, W, 3) texture gets alpha 255, a list of 16 numbers is a row-major
// transform) or throws InvalidInput naming the property, the value and
// what it accepts.
Value canonical_property(const std::string& name, const Value& v);
// Sets a canonical value (canonical_property's result); returns what changed.
UpdateType set_object_property(DataObject& obj, const std::string& name, const Value& canonical);

}  // namespace of

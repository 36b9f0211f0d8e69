#pragma once
// Newell's Bezier patch files (the Utah teapot, teacup and teaspoon, as in
// the 1991 "teaset" archive; no extension): a patch count, one line of 16
// one-based control point indices per patch (4 rows of 4), a vertex count
// and one "x,y,z" line per vertex. Each patch becomes a bicubic
// BSplineSurface (clamped knots 0,0,0,0,1,1,1,1); the file a Group of them.
// Errors name the line: FileFormatError.
#include <memory>
#include <string>
#include <string_view>

#include "openflipper/core/data_object.h"

namespace of::io {

// Refuses a file that does not start like a patch file ("no reader
// recognizes ..."), since files without an extension come here.
std::unique_ptr<DataObject> read_bezier_patches(const std::string& path);
std::unique_ptr<DataObject> parse_bezier_patches(std::string_view text, const std::string& path);  // for fuzzing
// True when text starts like a patch file: a count line, then 16 comma-separated integers.
bool looks_like_bezier_patches(std::string_view head);

}  // namespace of::io

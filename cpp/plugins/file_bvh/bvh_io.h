#pragma once
// BVH (Biovision hierarchy) files (plug-in file_bvh): a HIERARCHY of
// ROOT/JOINT blocks, each with an OFFSET, CHANNELS (any of X/Y/Z position
// and rotation, in any order) and child joints or an End Site, then MOTION
// with "Frames:", "Frame Time:" and one line of channel values per frame.
//
// Reading gives a Skeleton with one Animation named "take" (shown at the
// rest pose). Joint names are the rest of their line (names with blanks
// are kept); channel names are matched in any letter case. Kept with a
// warning: more or fewer frame lines than "Frames:" says, a joint without
// an OFFSET (0 0 0), repeated joint names. Refused with FileFormatError
// naming the line: a missing or extra brace, an unknown keyword or channel
// name, a CHANNELS count that its names do not match, a frame line with
// fewer or more values than the hierarchy has channels, a value that is
// not a number, a frame time that is not positive.
//
// Writing prints every number in its shortest form that reads back to the
// same double (std::to_chars), so write-then-read is exact; the animation
// written is the pose's, else the first (others are left out, with a
// warning).
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// The animation name a BVH file's motion gets.
inline constexpr const char* kBvhAnimation = "take";

std::unique_ptr<DataObject> read_bvh(const std::string& path, const FileOptions& opts = {});
// Writes a Skeleton; throws InvalidInput for other types.
void write_bvh(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

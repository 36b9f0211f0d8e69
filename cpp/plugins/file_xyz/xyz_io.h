#pragma once
// Plain-text point clouds (plug-in file_xyz).
// XYZ: one point per line, "x y z" with optionally three more columns:
// normals, or colors when the first point's extra columns are integers
// (0..255). PTS (Leica): an optional point-count line, then "x y z
// [intensity] [r g b]"; count lines between blocks are skipped.
// Blank lines and '#' comments are skipped in both. Every line must have as
// many columns as the first.
// Writes XYZ ("x y z" plus normals, or integer colors when there are no
// normals) and PTS ("x y z" plus integer colors).
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// Throw FileFormatError naming the file, the line and the problem.
std::unique_ptr<DataObject> read_xyz(const std::string& path, const FileOptions& opts = {});
std::unique_ptr<DataObject> read_pts(const std::string& path, const FileOptions& opts = {});
// Write a PointCloud; throw InvalidInput for other types.
void write_xyz(const DataObject& obj, const std::string& path, const FileOptions& opts = {});
void write_pts(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

#pragma once
// Object File Format (OFF) reader and writer (plug-in file_off).
// Reads OFF, COFF, NOFF, CNOFF, STOFF headers (counts on the header line or
// the next, edge count optional), '#' comments anywhere, face records that
// wrap over several lines, per-vertex and per-face colors (0..1 floats or
// 0..255 integers, 3 or 4 components at the end of the record's line).
// Faces with fewer than 3 vertices are skipped with a warning. Binary and
// 4D OFF are rejected with a clear error.
// Writes OFF (COFF when the mesh has vertex colors).
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// Throws FileFormatError naming the file, the line and the problem.
std::unique_ptr<DataObject> read_off(const std::string& path, const FileOptions& opts = {});
// Writes a TriangleMesh or PolyMesh; throws InvalidInput for other types.
void write_off(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

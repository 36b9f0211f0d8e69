#pragma once
// STL reader and writer (plug-in file_stl).
// Reads binary STL (recognised by its size: 84 + 50 * count bytes) and
// ASCII STL (any number of `solid` blocks, empty ones included). Corners
// with exactly equal coordinates are welded into one vertex (-0 equals +0),
// so the result has connectivity. A file without triangles is an error
// (there is nothing to load). Facet normals and attribute bytes are ignored.
// Writes binary STL (ASCII when FileOptions::binary is false); polygons are
// fan-triangulated, coordinates become float (the format has nothing else).
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// Throws FileFormatError naming the file, the line or byte and the problem.
std::unique_ptr<DataObject> read_stl(const std::string& path, const FileOptions& opts = {});
// Writes a TriangleMesh or PolyMesh; throws InvalidInput for other types.
void write_stl(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

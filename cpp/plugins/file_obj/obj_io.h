#pragma once
// Wavefront OBJ reader and writer (plug-in file_obj).
// Reads: v (with optional r g b colors), vt, vn, f with v, v/vt, v//vn,
// v/vt/vn and negative (relative) indices. Texture coordinates and normals
// are kept when each vertex always uses the same one; l, p, groups,
// materials and free-form geometry are ignored. A file with vertices but no
// faces (only `l` lines, say) loads as a mesh with zero faces: the vertices
// are data the user may want; a file without vertices is an error.
// Writes: v (with colors when the mesh has vertex colors) and f.
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// Throws FileFormatError naming the file, the line and the problem.
std::unique_ptr<DataObject> read_obj(const std::string& path, const FileOptions& opts = {});
// Writes a TriangleMesh or PolyMesh; throws InvalidInput for other types.
void write_obj(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

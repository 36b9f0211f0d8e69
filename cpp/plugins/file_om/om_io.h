#pragma once
// OpenMesh's native OM format (plug-in file_om), through OpenMesh's own
// reader and writer. The header is checked first (magic, mesh kind,
// counts that fit the file size), so a damaged or lying file gets a clear
// error and no huge allocation. Reads positions, faces, vertex normals,
// vertex and face colors, texture coordinates; writes positions (double),
// faces and colors.
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// Throws FileFormatError naming the file and the problem.
std::unique_ptr<DataObject> read_om(const std::string& path, const FileOptions& opts = {});
// Writes a TriangleMesh or PolyMesh; throws InvalidInput for other types.
void write_om(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

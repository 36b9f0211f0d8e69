#pragma once
// Stanford PLY reader and writer (plug-in file_ply).
// Reads ASCII, binary little- and big-endian; vertex positions, normals,
// colors (uchar 0..255 or float 0..1), texture coordinates, radius; faces
// as `face` lists (vertex_indices / vertex_index) with optional colors, or
// `tristrips` lists with -1 restarts. Other elements and properties are
// skipped. A file without faces (no face element, or `face 0`) is a point
// cloud; FileOptions::prefer_type = "PointCloud" reads any PLY as one.
// Writes binary little-endian (ASCII when FileOptions::binary is false):
// double positions (lossless), uchar RGBA colors; meshes with faces (and
// face colors), point clouds with double normals and float radii.
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// Throws FileFormatError naming the file, the line or byte and the problem.
std::unique_ptr<DataObject> read_ply(const std::string& path, const FileOptions& opts = {});
// Writes a TriangleMesh, PolyMesh or PointCloud; throws InvalidInput for other types.
void write_ply(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

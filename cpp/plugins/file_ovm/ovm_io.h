#pragma once
// OpenVolumeMesh files (plug-in file_ovm): the ASCII .ovm format and the
// chunked binary .ovmb format of OpenVolumeMesh 3. Both keep the file's
// own numbering of edges, faces and half-faces, and the properties of
// every entity (vertices, edges, half-edges, faces, half-faces, cells, the
// mesh) whose type is numeric: scalars and 2-4 component vectors; other
// property types (strings, handle lists, maps) are skipped with a warning.
// A file whose cells are all closed tets (hexes) reads as a TetrahedralMesh
// (HexahedralMesh); otherwise as a polyhedral VolumeMesh.
// Writers: every volume mesh; .ovmb marks tet and hex meshes as such, with
// hex faces in the order OpenVolumeMesh's HexahedralMesh checks.
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

std::unique_ptr<DataObject> read_ovm(const std::string& path, const FileOptions& opts = {});
void write_ovm(const DataObject& obj, const std::string& path, const FileOptions& opts = {});
std::unique_ptr<DataObject> read_ovmb(const std::string& path, const FileOptions& opts = {});
void write_ovmb(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

#pragma once
// cinolib's .hedra polyhedral mesh format (plug-in file_hedra): a header
// "nv nf np", nv vertex lines "x y z", nf face lines "k v1 .. vk" (vertices
// from 1), np cell lines "k f1 .. fk" (faces from 1, positive when the face
// as listed runs counter-clockwise seen from outside the cell, negative for
// the other way round). Cells whose faces' signs do not make a consistent,
// closed surface (files exist) are re-oriented, with a warning. Cells of any shape; a file whose
// cells are all tets or hexes reads as a TetrahedralMesh / HexahedralMesh.
// Writes every volume mesh (its faces and half-faces).
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

std::unique_ptr<DataObject> read_hedra(const std::string& path, const FileOptions& opts = {});
void write_hedra(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

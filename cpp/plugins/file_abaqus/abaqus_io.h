#pragma once
// Abaqus .inp meshes (plug-in file_abaqus): *NODE, *ELEMENT (TYPE= and
// ELSET=) and *ELSET blocks; solid elements (C3D4, C3D10, C3D8, C3D8R,
// C3D8I, C3D20, C3D20R, C3D6, C3D15, C3D5) as cells, shell, membrane and
// plane elements (S3, S4, CPE4, CPS4, M3D4, ...) as surface elements;
// second-order elements as their corners, with a warning. Node and
// element numbers are kept as the properties "abaqus:node_id" and
// "abaqus:element_id" when they are not 1, 2, 3, ... in order; element
// sets as the cell / surface element property "abaqus:elset" (1 + the
// set's index in the group names). Other keywords (*HEADING, *MATERIAL,
// *BOUNDARY, *STEP, ...) are skipped with a warning. A file without solid
// elements reads as a surface mesh.
// Writes *NODE, *ELEMENT blocks (C3D4, C3D8, C3D6, C3D5, S3, S4) and the sets.
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

std::unique_ptr<DataObject> read_inp(const std::string& path, const FileOptions& opts = {});
void write_inp(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

#pragma once
// Gmsh .msh reader and writer (plug-in file_gmsh).
// Reads MSH 2.0 to 2.2 and 4.1, ASCII and binary (either byte order):
// nodes (any tags), elements (3-D ones as cells; 2-D ones as surface
// elements; points and lines dropped with a warning), $PhysicalNames,
// $Entities (the physical tags of 4.1 elements), $NodeData and
// $ElementData (vertex, cell and surface element properties named by the
// view). Every element keeps its physical and geometrical (entity) tag as
// the properties "gmsh:physical" and "gmsh:geometrical". Second- and
// higher-order elements are read as their corner nodes, with a warning;
// their other nodes stay as vertices no cell uses. Unknown sections
// ($Periodic, $Parametrizations, ...) are skipped with a warning, and a
// misspelled section end ("$EndElememtData") is taken as the end.
// MSH 4.0 is refused with a message saying so.
// Writes MSH 4.1, binary unless FileOptions::binary is false, with
// $PhysicalNames, $Entities, nodes, elements (surface elements first) and
// the other vertex and cell properties as $NodeData / $ElementData.
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

std::unique_ptr<DataObject> read_msh(const std::string& path, const FileOptions& opts = {});
void write_msh(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

#pragma once
// Medit .mesh (INRIA's ASCII mesh format, as libigl, cinolib, TetGen,
// MMG and sibl write it) reader and writer (plug-in file_medit).
// Reads MeshVersionFormatted 1 or 2, Dimension 2 or 3, Vertices,
// Triangles, Quadrilaterals, Tetrahedra, Hexahedra, Prisms and Pyramids
// with their references (the vertex, cell and surface element property
// "medit:ref"), keywords in any case, '#' comments. Edges, Corners,
// Ridges and other sections are skipped with a warning. A file with no
// volume cells reads as a surface mesh of its triangles and quads.
// Writes MeshVersionFormatted 2 with every section the mesh has (cells
// grouped by type: a mixed mesh's cells come back tets first).
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

// Throws FileFormatError naming the file, the line and the problem.
std::unique_ptr<DataObject> read_medit(const std::string& path, const FileOptions& opts = {});
// Writes a TetrahedralMesh, HexahedralMesh or VolumeMesh of tets, hexes,
// prisms and pyramids; throws InvalidInput for polyhedral cells.
void write_medit(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

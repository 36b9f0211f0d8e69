#pragma once
// Legacy VTK .vtk UNSTRUCTURED_GRID reader and writer (plug-in file_vtk).
// Reads versions 2.0 to 5.1, ASCII and BINARY (big-endian): POINTS of
// any number type; CELLS in the classic layout or 5.1's OFFSETS and
// CONNECTIVITY; CELL_TYPES tetra, hexahedron, wedge (VTK's vertex order,
// turned into Gmsh's), pyramid and their quadratic forms (read as their
// corners, with a warning) as cells; triangles, quads and polygons (and
// their quadratic forms) as surface elements; vertices and lines dropped
// with a warning. POINT_DATA and CELL_DATA (SCALARS, VECTORS, NORMALS,
// TENSORS, TEXTURE_COORDINATES, FIELD arrays) become vertex, cell and
// surface element properties. Other datasets are refused.
// Writes version 4.2, BINARY unless FileOptions::binary is false: cells,
// then surface elements, and every numeric property as SCALARS or
// FIELD arrays (blanks in names become '_', as the format needs).
#include <memory>
#include <string>

#include "openflipper/core/file_format_registry.h"

namespace of::io {

std::unique_ptr<DataObject> read_vtk(const std::string& path, const FileOptions& opts = {});
void write_vtk(const DataObject& obj, const std::string& path, const FileOptions& opts = {});

}  // namespace of::io

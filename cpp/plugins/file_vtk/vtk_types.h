#pragma once
// VTK's cell type numbers and data type names, as the legacy reader and
// writer map them.
#include <cstdint>
#include <string>

#include "openflipper/core/array.h"
#include "openflipper/types/volume/cell_shapes.h"

namespace of::io::vtk {

struct VtkCellType {
    int code;
    int nodes;    // 0: any (polygon)
    int dim;      // 0, 1 dropped; 2 surface element; 3 cell
    int corners;  // nodes kept (0: all, for polygons)
    bool quadratic;
    volume::CellType cell;
    const char* name;
};

const VtkCellType* cell_type(int code);
// VTK's vertex order of a wedge lists its triangles the other way round
// from Gmsh's (ours): the same permutation converts both ways.
constexpr int kWedgeOrder[6] = {0, 2, 1, 3, 5, 4};

// A legacy data type name ("float", "vtktypeint64") as our dtype; false for unknown names.
bool parse_data_type(const std::string& name, DType& out, size_t& bytes);
// The legacy name of a dtype.
const char* data_type_name(DType t);

}  // namespace of::io::vtk

#pragma once
// Gmsh element types: node counts, dimensions and the corner shape each
// reads as (higher-order elements keep their first, corner, nodes).
#include <cstdint>

#include "openflipper/types/volume/cell_shapes.h"

namespace of::io::msh {

struct ElementType {
    int code = 0;
    int nodes = 0;    // nodes per element
    int dim = 0;      // 0 point, 1 line, 2 surface, 3 volume
    int corners = 0;  // nodes kept
    int order = 1;
    volume::CellType cell{};  // dim 3: the cell shape
    const char* name = "";
};

// The type of a Gmsh code, or nullptr for codes this reader does not know.
const ElementType* element_type(int code);
// The first-order code of a cell shape (4 tet, 5 hex, 6 prism, 7 pyramid) or surface polygon (2, 3).
int cell_code(volume::CellType t);
int polygon_code(int corners);

}  // namespace of::io::msh

#include "openflipper/plugins/file_gmsh/msh_elements.h"

namespace of::io::msh {

using volume::CellType;

namespace {

constexpr ElementType kTypes[] = {
    {1, 2, 1, 2, 1, {}, "line"},
    {2, 3, 2, 3, 1, {}, "triangle"},
    {3, 4, 2, 4, 1, {}, "quadrangle"},
    {4, 4, 3, 4, 1, CellType::Tetrahedron, "tetrahedron"},
    {5, 8, 3, 8, 1, CellType::Hexahedron, "hexahedron"},
    {6, 6, 3, 6, 1, CellType::Wedge, "prism"},
    {7, 5, 3, 5, 1, CellType::Pyramid, "pyramid"},
    {8, 3, 1, 2, 2, {}, "line3"},
    {9, 6, 2, 3, 2, {}, "triangle6"},
    {10, 9, 2, 4, 2, {}, "quadrangle9"},
    {11, 10, 3, 4, 2, CellType::Tetrahedron, "tetrahedron10"},
    {12, 27, 3, 8, 2, CellType::Hexahedron, "hexahedron27"},
    {13, 18, 3, 6, 2, CellType::Wedge, "prism18"},
    {14, 14, 3, 5, 2, CellType::Pyramid, "pyramid14"},
    {15, 1, 0, 1, 1, {}, "point"},
    {16, 8, 2, 4, 2, {}, "quadrangle8"},
    {17, 20, 3, 8, 2, CellType::Hexahedron, "hexahedron20"},
    {18, 15, 3, 6, 2, CellType::Wedge, "prism15"},
    {19, 13, 3, 5, 2, CellType::Pyramid, "pyramid13"},
    {20, 9, 2, 3, 3, {}, "triangle9"},
    {21, 10, 2, 3, 3, {}, "triangle10"},
    {22, 12, 2, 3, 4, {}, "triangle12"},
    {23, 15, 2, 3, 4, {}, "triangle15"},
    {24, 15, 2, 3, 5, {}, "triangle15i"},
    {25, 21, 2, 3, 5, {}, "triangle21"},
    {26, 4, 1, 2, 3, {}, "line4"},
    {27, 5, 1, 2, 4, {}, "line5"},
    {28, 6, 1, 2, 5, {}, "line6"},
    {29, 20, 3, 4, 3, CellType::Tetrahedron, "tetrahedron20"},
    {30, 35, 3, 4, 4, CellType::Tetrahedron, "tetrahedron35"},
    {31, 56, 3, 4, 5, CellType::Tetrahedron, "tetrahedron56"},
    {36, 16, 2, 4, 3, {}, "quadrangle16"},
    {37, 25, 2, 4, 4, {}, "quadrangle25"},
    {92, 64, 3, 8, 3, CellType::Hexahedron, "hexahedron64"},
    {93, 125, 3, 8, 4, CellType::Hexahedron, "hexahedron125"},
};

}  // namespace

const ElementType* element_type(int code) {
    for (const auto& t : kTypes)
        if (t.code == code) return &t;
    return nullptr;
}

int cell_code(CellType t) {
    switch (t) {
        case CellType::Tetrahedron: return 4;
        case CellType::Hexahedron: return 5;
        case CellType::Wedge: return 6;
        case CellType::Pyramid: return 7;
    }
    return 0;
}

int polygon_code(int corners) { return corners == 3 ? 2 : corners == 4 ? 3 : 0; }

}  // namespace of::io::msh

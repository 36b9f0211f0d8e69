#include "openflipper/plugins/file_vtk/vtk_types.h"

#include <algorithm>
#include <cctype>

namespace of::io::vtk {

using volume::CellType;

namespace {

constexpr VtkCellType kTypes[] = {
    {1, 1, 0, 1, false, {}, "vertex"},
    {2, 0, 0, 0, false, {}, "poly vertex"},
    {3, 2, 1, 2, false, {}, "line"},
    {4, 0, 1, 0, false, {}, "poly line"},
    {5, 3, 2, 3, false, {}, "triangle"},
    {6, 0, 2, 0, false, {}, "triangle strip"},
    {7, 0, 2, 0, false, {}, "polygon"},
    {9, 4, 2, 4, false, {}, "quad"},
    {10, 4, 3, 4, false, CellType::Tetrahedron, "tetra"},
    {12, 8, 3, 8, false, CellType::Hexahedron, "hexahedron"},
    {13, 6, 3, 6, false, CellType::Wedge, "wedge"},
    {14, 5, 3, 5, false, CellType::Pyramid, "pyramid"},
    {21, 3, 1, 2, true, {}, "quadratic edge"},
    {22, 6, 2, 3, true, {}, "quadratic triangle"},
    {23, 8, 2, 4, true, {}, "quadratic quad"},
    {24, 10, 3, 4, true, CellType::Tetrahedron, "quadratic tetra"},
    {25, 20, 3, 8, true, CellType::Hexahedron, "quadratic hexahedron"},
    {26, 15, 3, 6, true, CellType::Wedge, "quadratic wedge"},
    {27, 13, 3, 5, true, CellType::Pyramid, "quadratic pyramid"},
    {28, 9, 2, 4, true, {}, "biquadratic quad"},
    {29, 27, 3, 8, true, CellType::Hexahedron, "triquadratic hexahedron"},
    {34, 6, 2, 3, true, {}, "biquadratic triangle"},
};

struct TypeName {
    const char* name;
    DType dtype;
    size_t bytes;  // in a binary file
};
constexpr TypeName kNames[] = {
    {"bit", DType::Bool, 0},           {"unsigned_char", DType::UInt8, 1}, {"char", DType::Int32, 1},
    {"short", DType::Int32, 2},        {"unsigned_short", DType::Int32, 2}, {"int", DType::Int32, 4},
    {"unsigned_int", DType::UInt32, 4}, {"long", DType::Int64, 8},          {"unsigned_long", DType::Int64, 8},
    {"vtktypeint64", DType::Int64, 8}, {"vtktypeuint64", DType::Int64, 8}, {"vtkidtype", DType::Int64, 8},
    {"float", DType::Float32, 4},      {"double", DType::Float64, 8},
};

}  // namespace

const VtkCellType* cell_type(int code) {
    for (const auto& t : kTypes)
        if (t.code == code) return &t;
    return nullptr;
}

bool parse_data_type(const std::string& name, DType& out, size_t& bytes) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const auto& t : kNames)
        if (n == t.name) {
            out = t.dtype, bytes = t.bytes;
            return true;
        }
    return false;
}

const char* data_type_name(DType t) {
    switch (t) {
        case DType::Bool:
        case DType::UInt8: return "unsigned_char";
        case DType::Int32: return "int";
        case DType::UInt32: return "unsigned_int";
        case DType::Int64: return "vtktypeint64";
        case DType::Float32: return "float";
        case DType::Float64: return "double";
    }
    return "double";
}

}  // namespace of::io::vtk

#pragma once
// The reference cells of a volume mesh: which vertex tuples make a
// tetrahedron, hexahedron, wedge or pyramid, and their faces.
//
// Vertex order is VTK's for tets, hexes and pyramids (Gmsh, Medit and
// Abaqus agree) and Gmsh's for wedges (VTK's wedge lists its triangles the
// other way round; the VTK reader and writer swap them). A cell is
// positively oriented when its volume (right-hand rule) is positive:
// det(v1 - v0, v2 - v0, v3 - v0) > 0 for a tet, v4 above the face
// v0 v1 v2 v3 seen counter-clockwise for a hex.
//
// Faces are listed as a cell's half-faces are in OpenVolumeMesh: seen
// from outside the face looking into the cell, counter-clockwise, so each
// half-face's normal points into its cell and the free half-faces of the
// boundary point out of the volume. Tet faces are OpenVolumeMesh's
// (0 1 2), (0 2 3), (0 3 1), (1 3 2). Hex faces come in opposite pairs
// (top, bottom, front, back, left, right) in the order OpenVolumeMesh's
// HexahedralMesh checks, so files written from them read as hexahedral
// meshes there.
#include <array>
#include <cstdint>
#include <span>

namespace of::volume {

// VTK cell type numbers, used as the shape code of cells given by vertices.
enum class CellType : uint8_t {
    Tetrahedron = 10,
    Hexahedron = 12,
    Wedge = 13,
    Pyramid = 14,
};

struct CellShapeInfo {
    CellType type;
    const char* name;  // "tetrahedron"
    uint8_t n_vertices;
    uint8_t n_faces;
    uint8_t n_edges;
    std::array<uint8_t, 6> face_size;                   // vertices of face k
    std::array<std::array<uint8_t, 4>, 6> faces;        // local vertex loops (normals into the cell)
};

// The shape of a VTK code, or nullptr for other codes.
const CellShapeInfo* cell_shape(CellType t);
const CellShapeInfo* cell_shape(uint8_t vtk_code);
const CellShapeInfo& tetrahedron();
const CellShapeInfo& hexahedron();

// Total number of face corners of a cell of shape s.
inline int face_corners(const CellShapeInfo& s) {
    int n = 0;
    for (int k = 0; k < s.n_faces; ++k) n += s.face_size[size_t(k)];
    return n;
}

// A cell's vertex tuple from its half-faces, each given as its vertex loop
// as the cell's half-face (normal into the cell). Inverse of the shape's
// face table: a tuple whose faces are written and read back comes out
// unchanged, whatever the faces' orientation (a cell meeting an inverted
// neighbour may see a shared face the other way round). For faces in
// another order (other programs' files) the tuple follows the faces'
// orientation. Returns false when the faces do not make a cell of that
// shape. loops[k] holds face_size vertices of half-face k.
bool tet_from_faces(std::span<const std::array<int32_t, 4>, 4> loops, std::array<int32_t, 4>& tet);
bool hex_from_faces(std::span<const std::array<int32_t, 4>, 6> loops, std::array<int32_t, 8>& hex);

}  // namespace of::volume

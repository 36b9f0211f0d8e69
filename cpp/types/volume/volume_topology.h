#pragma once
// The connectivity of a cell complex, as OpenVolumeMesh numbers it:
// vertices; edges (from, to), half-edge 2e runs from -> to and 2e + 1 back;
// faces as loops of vertices (and of half-edges), half-face 2f sees the
// loop as stored and 2f + 1 reversed; cells as lists of half-faces whose
// normals point into the cell, so the boundary's free half-faces (no cell
// on their side, one on the other) point out of the volume.
//
// Faces and Edges are built in parallel (TBB) from cells given by their
// vertices (tets, hexes, wedges, pyramids), or completed from faces given
// by files (.ovm, .hedra). Both are immutable once built, shared between
// a mesh and its copies (undo, clones) until the topology changes.
//
// Numbering is deterministic: faces in the order of the first cell that
// uses them (cell order, then the cell's local face order), the face
// taking that cell's view as its own (half-face 2f); edges likewise in
// the order of the first face corner that uses them. A file written from
// this numbering and read back gives the same arrays.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "openflipper/memory/uninitialized_allocator.h"
#include "openflipper/types/volume/cell_shapes.h"

namespace of::volume {

// Index arrays: resize() does not zero, big blocks are recycled.
using IndexArray = std::vector<int32_t, memory::UninitializedAllocator<int32_t>>;
constexpr int32_t kNone = -1;

// Cells given by their vertex tuples. Uniform meshes (all cells of one
// shape) leave types and offsets empty.
struct CellVertices {
    CellType shape = CellType::Tetrahedron;  // of every cell when types is empty
    std::vector<uint8_t> types;             // empty, or the CellType of each cell
    IndexArray offsets;                     // empty (uniform), or C + 1 into vertices
    IndexArray vertices;

    size_t n_cells() const;
    std::span<const int32_t> cell(size_t c) const;
    CellType type(size_t c) const { return types.empty() ? shape : CellType(types[c]); }
    bool uniform() const { return types.empty(); }
};

struct Faces {
    IndexArray face_offsets;    // F + 1 into face_vertices
    IndexArray face_vertices;   // each face's vertex loop
    IndexArray cell_offsets;    // C + 1 into cell_halffaces
    IndexArray cell_halffaces;  // half-faces of each cell (normals into the cell)
    IndexArray halfface_cell;   // 2F: the cell on each half-face, or kNone
    // Found while building (the input is kept as it is):
    size_t orientation_conflicts = 0;  // from cell vertices: faces whose two cells both list them the same way
                                       // round; from given faces: cells with a face the wrong way round
    size_t non_manifold_faces = 0;     // faces of more than two cells (split into several faces)

    size_t n_faces() const { return face_offsets.empty() ? 0 : face_offsets.size() - 1; }
    size_t n_cells() const { return cell_offsets.empty() ? 0 : cell_offsets.size() - 1; }
    size_t face_size(size_t f) const { return size_t(face_offsets[f + 1] - face_offsets[f]); }
    std::span<const int32_t> face(size_t f) const {
        return {face_vertices.data() + face_offsets[f], face_size(f)};
    }
    std::span<const int32_t> cell(size_t c) const {
        return {cell_halffaces.data() + cell_offsets[c], size_t(cell_offsets[c + 1] - cell_offsets[c])};
    }
    // Vertex i of half-face h's loop (2f: as stored; 2f + 1: reversed, same first vertex).
    int32_t halfface_vertex(int32_t h, size_t i) const {
        const size_t f = size_t(h >> 1), n = face_size(f);
        return face_vertices[size_t(face_offsets[f]) + ((h & 1) ? (n - i) % n : i)];
    }
    // A free half-face of the boundary: no cell on it, one on the other side (its normal points out).
    bool is_boundary_halfface(int32_t h) const { return halfface_cell[size_t(h)] == kNone && halfface_cell[size_t(h ^ 1)] != kNone; }
};

struct Edges {
    IndexArray edges;           // 2E: from, to
    IndexArray face_halfedges;  // parallel to Faces::face_vertices: the half-edge leaving each corner
    size_t n_edges() const { return edges.size() / 2; }
};

// Faces of cells given by vertices (indices < n_vertices, checked by the
// caller). Faces shared by two cells are paired whatever their
// orientation; conflicts and faces of more than two cells are counted.
Faces faces_from_cells(const CellVertices& cells, size_t n_vertices);

// Faces as a file gives them: vertex loops and cells as half-face lists.
// Checks indices, that no half-face belongs to two cells and that each
// cell's faces close up (every edge in two of them); throws InvalidInput
// naming the face or cell. Cells that close with a face the wrong way
// round are kept and counted in orientation_conflicts.
Faces faces_from_loops(IndexArray face_offsets, IndexArray face_vertices, IndexArray cell_offsets,
                       IndexArray cell_halffaces, size_t n_vertices);

// Faces given by half-edge loops over given edges (OpenVolumeMesh files;
// edge vertices checked by the caller). Checks that each face's half-edges
// form a closed loop; throws InvalidInput naming the face.
Faces faces_from_halfedges(const Edges& edges, const IndexArray& face_offsets, IndexArray cell_offsets,
                           IndexArray cell_halffaces, size_t n_vertices);

// The edges of a set of faces (numbered by first use, see above).
Edges edges_from_faces(const Faces& faces, size_t n_vertices);

// Cells of a tet or hex mesh given by faces, as vertex tuples (see
// tet_from_faces); throws InvalidInput naming the first cell that is not
// a closed tet / hex.
IndexArray cell_tuples_from_faces(const Faces& faces, CellType shape);

}  // namespace of::volume

#pragma once
// Part of build_mesh (mesh_build.cpp): a reader's faces made fit for a
// halfedge mesh. Consecutive repeated vertices are removed, faces with
// fewer than 3 distinct vertices dropped, polygons that repeat a vertex
// split there into simple polygons, polygons fan-triangulated when asked. A view on the input arrays when nothing needed cleaning (the
// common case), else owned copies.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "openflipper/types/load_repairs.h"
#include "openflipper/types/mesh_arrays.h"

namespace of {

struct CleanFaces {
    const uint32_t* offsets = nullptr;  // n + 1 entries, CSR into corners
    const uint32_t* corners = nullptr;
    size_t n = 0;
    bool triangles = true;  // every face has 3 corners
    std::vector<uint32_t> own_offsets{0}, own_corners, own_source, own_corner_source;

    size_t size() const { return n; }
    size_t n_corners() const { return offsets[n]; }
    // The input face of face f.
    uint32_t source(size_t f) const { return own_source.empty() ? uint32_t(f) : own_source[f]; }
    // The input corner (index into face_indices) of corner k.
    uint32_t corner_source(size_t k) const { return own_source.empty() ? uint32_t(k) : own_corner_source[k]; }
};

// What one pass over the faces tells: whether every index is below
// n_vertices, whether every face is a triangle (offsets 3f; true for no
// faces), and whether moreover every triangle has three distinct vertices
// (and there is one), which clean_faces then keeps as they are. Readers
// that learn these while parsing hand them on instead of scanning again.
struct FaceFacts {
    bool in_range = false;
    bool clean_triangles = false;
    bool triangles = false;
    friend bool operator==(const FaceFacts&, const FaceFacts&) = default;
};

// The pass itself, in parallel (offsets as check_attribute_sizes leaves
// them: the first 0, the last the number of indices).
FaceFacts scan_faces(const MeshArrays& a);

// Fills c from a, whose faces have the given facts (in range); counts
// dropped faces and split polygons in *repairs when given.
void clean_faces(const MeshArrays& a, const FaceFacts& facts, bool triangulate, LoadRepairs* repairs, CleanFaces& c);

}  // namespace of

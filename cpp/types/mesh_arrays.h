#pragma once
// MeshArrays: a mesh as flat arrays (structure of arrays), the common
// currency of fast file readers, writers, numpy and mesh_info.
#include <cstdint>
#include <vector>

#include "openflipper/memory/uninitialized_allocator.h"
#include "openflipper/types/point_buffer.h"

namespace of {

// Face indices and offsets: resize(n) leaves them unset for the reader to
// write; big blocks are recycled (memory/uninitialized_allocator.h).
using IndexBuffer = memory::UninitializedVector<uint32_t>;

struct MeshArrays {
    PointBuffer points;                  // 3 per vertex
    IndexBuffer face_offsets;             // CSR: face f uses face_indices[face_offsets[f] .. face_offsets[f+1])
    IndexBuffer face_indices;             // face_offsets has n_faces + 1 entries (or is empty for no faces)
    std::vector<double> vertex_normals;  // empty or 3 per vertex
    std::vector<float> vertex_colors;    // empty or 4 (RGBA, 0..1) per vertex
    std::vector<float> face_colors;      // empty or 4 per face
    std::vector<float> vertex_texcoords; // empty or 2 per vertex
    // Empty or 2 per face corner (face_indices order): texture coordinates
    // that differ between the faces around a vertex (seams). The mesh keeps
    // them per halfedge (OpenMesh's halfedge texcoords), its topology intact.
    std::vector<float> corner_texcoords;

    size_t n_vertices() const { return points.size() / 3; }
    size_t n_faces() const { return face_offsets.empty() ? 0 : face_offsets.size() - 1; }
    bool all_triangles() const;
};

inline bool MeshArrays::all_triangles() const {
    for (size_t f = 0; f + 1 < face_offsets.size(); ++f)
        if (face_offsets[f + 1] - face_offsets[f] != 3) return false;
    return true;
}

}  // namespace of

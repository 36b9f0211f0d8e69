#pragma once
// MeshArrays: a mesh as flat arrays (structure of arrays), the common
// currency of fast file readers, writers, numpy and mesh_info.
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "openflipper/types/point_buffer.h"

namespace of {

// std::allocator, except that resize(n) leaves new elements default-
// initialized (unset, for integers): readers size their face arrays and
// then write every element; zeroing them first is a serial pass over
// 17 MB at 1M faces, as long as the parse itself.
template <class T>
struct NoZeroAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = NoZeroAllocator<U>;
    };
    NoZeroAllocator() = default;
    template <class U>
    explicit NoZeroAllocator(const NoZeroAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

// Face indices and offsets: resize(n) does not zero (NoZeroAllocator).
using IndexBuffer = std::vector<uint32_t, NoZeroAllocator<uint32_t>>;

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

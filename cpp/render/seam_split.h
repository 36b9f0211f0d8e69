#pragma once
// Texture seams for the GPU. A mesh may keep texture coordinates per
// halfedge (a seam: the faces around a vertex disagree) while a vertex
// buffer has one per vertex, so such a vertex is drawn once per texcoord.
// Render vertex v < n_vertices is mesh vertex v with its first corner's
// texcoord; the copies for the other texcoords follow.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace of {

struct SeamSplit {
    std::vector<uint32_t> source;  // render vertex n_vertices + i is a copy of mesh vertex source[i]
    std::vector<float> uv;         // 2 per render vertex

    size_t render_vertices(size_t n_vertices) const { return n_vertices + source.size(); }
    // Appends the copies' rows to per-vertex data of `width` values per vertex.
    template <class T>
    void extend(std::vector<T>& per_vertex, size_t width) const {
        per_vertex.reserve(per_vertex.size() + source.size() * width);
        for (uint32_t v : source)
            for (size_t k = 0; k < width; ++k) per_vertex.push_back(per_vertex[size_t(v) * width + k]);
    }
};

// corners: the mesh vertex of each triangle corner, rewritten in place to
// render vertices; corner_uv: 2 per corner.
SeamSplit split_seams(std::vector<uint32_t>& corners, const std::vector<float>& corner_uv, size_t n_vertices);

}  // namespace of

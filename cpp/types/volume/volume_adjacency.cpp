#include "openflipper/types/volume/volume_adjacency.h"

#include <algorithm>

#include "openflipper/types/volume/parallel_util.h"

namespace of::volume {

using detail::bucket_by_key;
using detail::exclusive_scan;
using detail::parallel_for_each;

namespace {

// The distinct vertices of cell c in the order its half-faces reach them;
// out(i, v) for each. Cells have few vertices: a linear search is fastest.
template <class Out>
size_t cell_vertex_set(const Faces& faces, size_t c, Out&& out) {
    thread_local std::vector<int32_t> seen;
    seen.clear();
    for (int32_t h : faces.cell(c))
        for (size_t i = 0; i < faces.face_size(size_t(h >> 1)); ++i) {
            const int32_t v = faces.halfface_vertex(h, i);
            if (std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
            out(seen.size(), v);
            seen.push_back(v);
        }
    return seen.size();
}

}  // namespace

void cell_vertex_sets(const Faces& faces, IndexArray& offsets, IndexArray& vertices) {
    const size_t nc = faces.n_cells();
    exclusive_scan(nc, [&](size_t c) { return int64_t(cell_vertex_set(faces, c, [](size_t, int32_t) {})); }, offsets);
    vertices.resize(size_t(offsets[nc]));
    parallel_for_each(nc, [&](size_t c) {
        int32_t* dst = vertices.data() + offsets[c];
        cell_vertex_set(faces, c, [&](size_t i, int32_t v) { dst[i] = v; });
    });
}

Adjacency build_adjacency(const Faces& faces, const Edges& edges, size_t n_vertices) {
    Adjacency a;
    IndexArray cv_offsets, cv;
    cell_vertex_sets(faces, cv_offsets, cv);
    IndexArray pair_cell(cv.size());
    parallel_for_each(faces.n_cells(), [&](size_t c) {
        for (int32_t p = cv_offsets[c]; p < cv_offsets[c + 1]; ++p) pair_cell[size_t(p)] = int32_t(c);
    });
    bucket_by_key(cv.size(), n_vertices, [&](size_t p) { return cv[p]; }, a.vertex_cell_offsets, a.vertex_cells);
    parallel_for_each(a.vertex_cells.size(), [&](size_t i) { a.vertex_cells[i] = pair_cell[size_t(a.vertex_cells[i])]; });

    const size_t nf = faces.n_faces();
    IndexArray corner_face(faces.face_vertices.size());
    parallel_for_each(nf, [&](size_t f) {
        for (int32_t p = faces.face_offsets[f]; p < faces.face_offsets[f + 1]; ++p) corner_face[size_t(p)] = int32_t(f);
    });
    bucket_by_key(edges.face_halfedges.size(), edges.n_edges(), [&](size_t p) { return edges.face_halfedges[p] >> 1; },
                  a.edge_face_offsets, a.edge_faces);
    parallel_for_each(a.edge_faces.size(), [&](size_t i) { a.edge_faces[i] = corner_face[size_t(a.edge_faces[i])]; });
    return a;
}

}  // namespace of::volume

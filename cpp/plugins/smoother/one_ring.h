#pragma once
// Every vertex's one-ring in the order of OpenMesh's vertex circulators
// (cvoh_iter / vv_iter, the deprecated default ones: clockwise,
// cw_rotated_halfedge_handle, starting at halfedge_handle(v)), gathered once
// so that smoothing iterations read flat arrays instead of walking the
// halfedge structure. Sums over a ring taken in this order have the bits of
// OpenMesh's circulator loops.
#include "openflipper/types/mesh_traits.h"

#include <cstdint>
#include <vector>

namespace of::smooth {

// fn(outgoing halfedge) around v in that order, without the circulator's bookkeeping.
template <class Fn>
void for_each_outgoing(const TriMesh& m, TriMesh::VertexHandle v, Fn&& fn) {
    const auto h0 = m.halfedge_handle(v);
    if (!h0.is_valid()) return;
    auto h = h0;
    do {
        fn(h);
        h = m.next_halfedge_handle(m.opposite_halfedge_handle(h));
    } while (h != h0);
}

// CSR: vertex v's neighbours are vertex[begin[v] .. begin[v + 1]).
struct OneRings {
    std::vector<uint32_t> begin;  // n_vertices + 1 entries
    std::vector<int> vertex;      // neighbour (to-vertex of each outgoing halfedge)
    std::vector<int> edge;        // its edge; filled only when asked for
};

// In parallel; edges too when with_edges.
OneRings gather_one_rings(const TriMesh& mesh, bool with_edges);

}  // namespace of::smooth

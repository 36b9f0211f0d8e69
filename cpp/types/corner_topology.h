#pragma once
// Part of build_mesh (mesh_build.cpp): the halfedge connectivity of cleaned
// faces computed from the arrays alone, before any OpenMesh storage exists.
//
// Corner k of a face is the halfedge corner[k] -> corner[succ(k)]. The star
// of vertex u lists u's corners in corner order; each goes to a vertex (to)
// and its face comes from one (from). Everything needed about u is
// inside its star: the partner of corner k (u -> v) is the corner v -> u,
// which is pred(j) for the corner j of u whose from is v, and j is also
// k's successor when rotating around u. So stars are processed
// independently, in parallel.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "openflipper/types/face_clean.h"

namespace of {

constexpr uint32_t kNoCorner = UINT32_MAX;

// Vertices to split: corner k moves to vertex n_vertices + new vertex (a
// copy of vertex_of[new vertex]) for each (k, new vertex) in moves.
struct FanSplits {
    std::vector<uint32_t> vertex_of;
    std::vector<std::pair<uint32_t, uint32_t>> moves;
};

struct CornerTopology {
    // A vertex on the boundary: its corner without partner (its opposite
    // is the boundary halfedge arriving at u) and the corner arriving at u
    // without partner (its opposite leaves u).
    struct Boundary {
        uint32_t vertex, out_corner, in_corner;
    };
    // IndexBuffers: recycled blocks on huge pages, every element written after resize.
    IndexBuffer star_start;  // n_vertices + 1
    IndexBuffer star;        // corners by vertex, ascending
    IndexBuffer he;          // halfedge of each corner: edge e owns halfedges 2e, 2e + 1
    std::vector<Boundary> boundary;
    size_t n_edges = 0;
    // Polygon faces only (empty for triangles): successor, predecessor and face of each corner.
    IndexBuffer succ_v, pred_v, face_v;

    uint32_t succ(uint32_t k) const { return succ_v.empty() ? (k % 3 == 2 ? k - 2 : k + 1) : succ_v[k]; }
    uint32_t pred(uint32_t k) const { return pred_v.empty() ? (k % 3 == 0 ? k + 2 : k - 1) : pred_v[k]; }
    uint32_t face(uint32_t k) const { return face_v.empty() ? k / 3 : face_v[k]; }
};

enum class Linked {
    Ok,        // t is complete: one fan per vertex, at most two faces per edge, consistent orientation
    Split,     // vertices with a closed fan beside other fans: apply splits and link again
    Fallback,  // what only add_face handles (its vertex copies): edges with more than two faces or
               // inconsistent orientation, or several open fans at a vertex
};

// Links the corners of c (indices < n_vertices). On Ok, he numbers the
// halfedges as OpenMesh's add_face would face by face: edges are created
// in corner order, the first corner of an edge gets its even halfedge.
Linked link_corners(const CleanFaces& c, size_t n_vertices, CornerTopology& t, FanSplits& splits);

}  // namespace of

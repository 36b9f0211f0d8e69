#pragma once
// Repairs on a mesh's flat arrays (rebuilt into a mesh afterwards): merging
// duplicate vertices and making face orientation consistent. Arrays, not
// the halfedge mesh, because a halfedge mesh cannot even hold two faces that
// disagree about a shared edge, or two copies of a vertex glued together.
#include <cstddef>

#include "openflipper/types/mesh_arrays.h"

namespace of::repair {

struct MergeResult {
    size_t merged_vertices = 0;  // vertices folded into another one
    size_t removed_faces = 0;    // faces left with < 3 distinct vertices, or duplicates of another face
};
// Vertices closer than `tolerance` (0: equal coordinates) become one, kept
// at the position of the lowest index of its group (groups are the
// connected sets of the "closer than" relation). Per-vertex attributes of
// the kept vertex stay; the order of the kept vertices is preserved.
MergeResult merge_duplicate_vertices(MeshArrays& a, double tolerance);

struct OrientResult {
    size_t flipped_faces = 0;
    size_t components = 0;  // sets of faces joined by manifold edges
};
// Flips faces so that faces sharing a manifold edge traverse it in opposite
// directions (breadth first from the lowest face of each component, which
// keeps its orientation). With `outward`, a closed component with negative
// signed volume is flipped as a whole.
OrientResult orient_faces(MeshArrays& a, bool outward);

}  // namespace of::repair

#pragma once
// Removal of degenerate triangles (zero area up to a tolerance) in place,
// keeping the mesh closed where it was: a needle (a very short edge) is
// collapsed, a cap (a vertex on the opposite edge) is resolved by flipping
// that longest edge (as CGAL's and PMP's removal of degenerate faces do).
// Only a face that neither fixes is deleted.
#include <cstddef>

#include "openflipper/types/mesh_traits.h"

namespace of::repair {

struct DegenerateResult {
    size_t collapses = 0, flips = 0, deleted = 0;
};

// A face is degenerate when its shortest edge or its smallest height is at
// most `tolerance` (a length). Garbage-collects the mesh.
DegenerateResult remove_degenerate_faces(TriMesh& mesh, double tolerance);

// Number of faces that are degenerate by the same test.
size_t count_degenerate_faces(const TriMesh& mesh, double tolerance);

}  // namespace of::repair

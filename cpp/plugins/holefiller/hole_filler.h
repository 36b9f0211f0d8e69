#pragma once
// Filling one boundary loop: minimum-weight triangulation, then (after
// Liepa 2003 and OpenFlipper's HoleFiller) refinement of the patch to the
// edge length around the hole and fairing, so the patch blends in.
#include <vector>

#include "openflipper/core/progress.h"
#include "openflipper/plugins/algorithm_common/remesh_ops.h"

namespace of::holes {

struct FillOptions {
    bool refine = true;  // split / collapse / flip / relax the patch to the hole's mean edge length
    bool fair = true;    // bi-Laplacian fairing of the patch's inner vertices
};

struct FillResult {
    bool filled = false;
    size_t faces = 0, vertices = 0;  // added
};

// Fills the loop through boundary halfedge h. `in` is a scratch face
// property (all 0 on entry and on return). Leaves deleted elements for the
// caller's garbage collection, so other loops' handles stay valid. A loop
// that cannot be closed without a non-manifold edge is left as it was.
FillResult fill_loop(TriMesh& mesh, TriMesh::HalfedgeHandle h, OpenMesh::FPropHandleT<uint8_t> in, const FillOptions& opt,
                     const Progress& progress);

}  // namespace of::holes

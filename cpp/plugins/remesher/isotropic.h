#pragma once
// Isotropic remeshing to a target edge length L (Botsch & Kobbelt 2004):
// per iteration split edges longer than 4/3 L, collapse edges shorter than
// 4/5 L, flip towards valence 6, relax tangentially and project the moved
// vertices back onto the input surface.
#include <cstddef>

#include "openflipper/core/progress.h"
#include "openflipper/plugins/algorithm_common/remesh_ops.h"

namespace of::remesh {

struct Options {
    double edge_length = 0;  // target L (> 0)
    int iterations = 10;
    bool project = true;     // back onto the input after each relaxation
};

struct Stats {
    size_t splits = 0, collapses = 0, flips = 0;
};

// Remeshes the faces of `region` (the whole mesh or a part) in place;
// the region's border and the mesh boundary keep their vertices. Reports
// progress, throws Cancelled between steps. Garbage-collects the mesh.
Stats isotropic(algo::Region& region, const Options& opt, Progress& progress);

}  // namespace of::remesh

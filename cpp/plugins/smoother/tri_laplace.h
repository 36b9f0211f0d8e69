#pragma once
// C2 smoothing (the tri-Laplacian L^3 with uniform umbrella weights, as in
// Kobbelt et al. 1998), which OpenMesh's JacobiLaplaceSmootherT only
// declares: its compute_new_positions() has no C2 case, so C2 there moves
// every active vertex to an uninitialised position. Same conventions as
// OpenMesh's smoother: selected vertices only when any is selected status-
// wise, boundary/locked/feature vertices (and those on feature edges) fixed,
// plus the two rings next to the boundary.
#include "openflipper/plugins/smoother/smooth_component.h"
#include "openflipper/types/mesh_traits.h"

#include <cstdint>
#include <vector>

namespace of::smooth {

class TriLaplace {
public:
    // Reads the status flags (selection, features, locks) and the one-rings once.
    TriLaplace(TriMesh& mesh, Component component, bool skip_features);

    // One Jacobi step p += 0.2 L^3 p (stable: L^3's spectrum lies in [-8, 0]),
    // the displacement projected onto the tangent plane, the normal, or not,
    // of the current vertex normals (updated first, as OpenMesh computes them).
    void step();

private:
    std::vector<TriMesh::Point> umbrella(const std::vector<TriMesh::Point>& x) const;

    TriMesh& mesh_;
    Component component_;
    std::vector<uint8_t> active_;   // per vertex
    std::vector<uint32_t> ring_begin_;
    std::vector<int> ring_;         // one-rings, OpenMesh's vv order (one_ring.h)
};

}  // namespace of::smooth

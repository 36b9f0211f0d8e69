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

namespace of::smooth {

// One Jacobi step p += 0.2 L^3 p (stable: L^3's spectrum lies in [-8, 0]),
// the displacement projected onto the tangent plane, the normal, or not.
void tri_laplace_step(TriMesh& mesh, Component component, bool skip_features);

}  // namespace of::smooth

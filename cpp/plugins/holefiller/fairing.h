#pragma once
// Fairing of a hole's patch: the free vertices solve the bi-Laplace
// equation (uniform umbrella operator applied twice, Kobbelt et al. 1998,
// "Interactive Multi-Resolution Modeling on Arbitrary Meshes") with every
// other vertex fixed, so the patch joins the surface around it with
// continuous tangents (a discrete thin plate).
#include <vector>

#include "openflipper/types/mesh_traits.h"

namespace of::holes {

// Moves `free_vertices` (each must have neighbours) to the solution; false
// (and nothing moved) when the system cannot be solved.
bool fair(TriMesh& mesh, const std::vector<TriMesh::VertexHandle>& free_vertices);

}  // namespace of::holes

#pragma once
// Boundary loops of a triangle mesh and their minimum-weight triangulation
// (Liepa 2003, "Filling Holes in Meshes", after Barequet & Sharir): over
// all triangulations of the loop, the one whose largest dihedral angle
// (with the mesh around it and within) is smallest, then the smallest
// area. O(n^3) time, O(n^2) memory in the loop's length n.
#include <array>
#include <vector>

#include "openflipper/types/mesh_traits.h"

namespace of::holes {

using VH = TriMesh::VertexHandle;
using HH = TriMesh::HalfedgeHandle;

// Every boundary loop as its boundary halfedges in order (h[i] ends where
// h[i+1] starts).
std::vector<std::vector<HH>> boundary_loops(const TriMesh& mesh);

// The loop through boundary halfedge h.
std::vector<HH> loop_of(const TriMesh& mesh, HH h);

// Triangles (vertex triples, oriented like the faces beside the hole)
// closing the loop without repeating a mesh edge, or an empty list when
// the loop admits none (e.g. a vertex met twice that blocks every choice).
// Loops longer than `max_dp` skip the O(n^3) search for a fan around a new
// centroid vertex, added to the mesh here.
std::vector<std::array<VH, 3>> triangulate(TriMesh& mesh, const std::vector<HH>& loop, size_t max_dp = 2000);

}  // namespace of::holes

#pragma once
// Face and vertex normals from the positions, with a choice of how the
// faces around a vertex are weighted (Jin, Lewis & Toth 2005 compare them):
// uniform (each face alike; OpenMesh's default), area (faces by their area)
// or angle (faces by their interior angle at the vertex; Thürmer & Wüthrich 1998).
#include <string>

#include "openflipper/types/mesh_traits.h"

namespace of::repair {

enum class Weighting { Uniform, Area, Angle };
Weighting weighting_from(const std::string& name);  // "uniform", "area", "angle"

// Unit face normals (Newell's method for polygons) and unit vertex
// normals; a vertex without faces (or whose faces cancel) gets (0, 0, 0).
template <class Mesh>
void compute_normals(Mesh& mesh, Weighting w);

extern template void compute_normals<TriMesh>(TriMesh&, Weighting);
extern template void compute_normals<PolyMesh>(PolyMesh&, Weighting);

}  // namespace of::repair

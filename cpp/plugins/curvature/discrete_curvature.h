#pragma once
// Discrete mean and Gaussian curvature per vertex (Meyer, Desbrun,
// Schroeder & Barr 2003, "Discrete Differential-Geometry Operators for
// Triangulated 2-Manifolds"): the cotangent Laplace-Beltrami operator over
// mixed Voronoi areas for H, the angle defect over the same areas for K.
#include <vector>

#include "openflipper/types/mesh_traits.h"

namespace of::curv {

struct VertexCurvature {
    std::vector<double> mean;      // H = -(Laplace-Beltrami x) . n / 2; 1/r on a sphere with outward normals
    std::vector<double> gaussian;  // K = angle defect / area; 1/r^2 on a sphere
    std::vector<double> area;      // mixed Voronoi area of each vertex (they sum to the mesh area)
};

// Isolated vertices get 0. At a boundary vertex the defect is pi - (sum of
// angles), the boundary's geodesic turning, so sum(K * area) = 2 pi chi
// (discrete Gauss-Bonnet) holds with boundaries too; H there uses the faces
// present and is only indicative.
VertexCurvature vertex_curvature(const TriMesh& mesh);

}  // namespace of::curv

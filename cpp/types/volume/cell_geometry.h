#pragma once
// Per-cell measures of a volume mesh, computed in parallel:
//   volume            signed (negative: an inverted cell). Tets exactly;
//                     hexes exactly for their trilinear map (2x2x2 Gauss
//                     points of det J); wedges, pyramids and polyhedra as
//                     the tets from the cell centroid to the fan-split
//                     faces (exact for planar faces).
//   radius_ratio      tets: 3 * inradius / circumradius, 1 for the regular
//                     tet, 0 for a flat one; negative for inverted tets.
//   min_dihedral      tets: the smallest angle between two faces, degrees
//                     (70.53 for the regular tet).
//   scaled_jacobian   hexes: the smallest normalized corner Jacobian over
//                     the 8 corners and the center (Verdict's definition),
//                     1 for a cube, <= 0 for inverted or folded hexes.
// Measures that do not apply to a cell's shape give NaN for it.
#include <string>
#include <vector>

#include "openflipper/types/volume/volume_mesh.h"

namespace of::volume {

enum class Quality { Volume, RadiusRatio, MinDihedral, ScaledJacobian };

const char* quality_name(Quality q);            // "volume", "radius_ratio", ...
Quality parse_quality(const std::string& name);  // throws InvalidInput listing the choices
// The measure info() and quality coloring use by default: radius ratio for
// tet meshes, scaled Jacobian for hex meshes, volume otherwise.
Quality default_quality(const VolumeMeshObject& vm);

std::vector<double> cell_volumes(const VolumeMeshObject& vm);
std::vector<double> cell_quality(const VolumeMeshObject& vm, Quality q);
// Centroid of each cell's vertices, 3 per cell.
std::vector<double> cell_centroids(const VolumeMeshObject& vm);

// Single-cell measures (p: the cell's vertex positions, 3 doubles each).
double tet_volume(const double* p0, const double* p1, const double* p2, const double* p3);
double tet_radius_ratio(const double* p0, const double* p1, const double* p2, const double* p3);
double tet_min_dihedral(const double* p0, const double* p1, const double* p2, const double* p3);
double hex_volume(const double* const p[8]);
double hex_scaled_jacobian(const double* const p[8]);

}  // namespace of::volume

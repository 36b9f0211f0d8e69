#pragma once
// Tessellation of B-splines: parameter samples dense enough that the
// polyline (curves) or the grid of triangles (surfaces) stays within a
// tolerance of the spline, estimated per knot span from sampled second
// derivatives (chord error <= h^2 |C''| / 8), and the triangle mesh of a
// surface with normals from its derivatives. Used by the to_mesh
// operation and by the renderers.
#include <utility>
#include <vector>

#include "openflipper/types/bspline_curve.h"
#include "openflipper/types/bspline_surface.h"
#include "openflipper/types/mesh_arrays.h"

namespace of {

constexpr int kMaxSegmentsPerSpan = 1024;

// Increasing parameters from the domain's start to its end, every knot
// included, at most kMaxSegmentsPerSpan segments per span (tolerance > 0,
// InvalidInput otherwise).
std::vector<double> curve_parameters(const BSplineCurve& c, double tolerance);
std::pair<std::vector<double>, std::vector<double>> surface_parameters(const BSplineSurface& s, double tolerance);

// The surface sampled on the grid u x v as triangles (two per cell, wound
// along S_u x S_v, cells' triangles with coincident corners left out), with
// unit normals; coincident grid points (collapsed edges, poles) become one
// vertex.
MeshArrays tessellate(const BSplineSurface& s, const std::vector<double>& u, const std::vector<double>& v);
MeshArrays tessellate(const BSplineSurface& s, double tolerance);

// Appends b to a, making points that are bitwise equal one vertex (patches
// that share a boundary sampled alike join without cracks).
void append_welded(MeshArrays& a, const MeshArrays& b);

}  // namespace of

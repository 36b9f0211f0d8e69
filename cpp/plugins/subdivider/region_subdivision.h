#pragma once
// One subdivision step on a region of a triangle mesh (selection_only):
// every edge whose faces all lie in the region gets a new vertex, and each
// region face is split by the new vertices on its edges (4 triangles for
// 3, 3 for 2, 2 for 1; the red-green pattern at the region's border). No
// edge of a face outside the region is split, so those faces stay as they
// are and no T-junction appears. Loop places the new vertices by its edge
// rule (Loop 1987; midpoints on the mesh boundary) and moves the old
// vertices all of whose faces lie in the region by its vertex rule (as
// OpenMesh's LoopT); midpoint places them at edge midpoints and moves none.
// New faces copy their face's properties (region, selection, colors); new
// vertices the first end's, with colors and texture coordinates averaged.
#include <OpenMesh/Core/Utils/Property.hh>
#include <cstdint>

#include "openflipper/types/mesh_traits.h"

namespace of::subdivision {

enum class RegionScheme { Loop, Midpoint };

// in: 1 for the region's faces. update_points (Loop): move the old inner
// vertices. Leaves deleted elements for the caller's garbage collection;
// throws InvalidInput if the mesh around the region is not manifold.
void subdivide_region(TriMesh& mesh, OpenMesh::FPropHandleT<uint8_t> in, RegionScheme scheme, bool update_points);

}  // namespace of::subdivision

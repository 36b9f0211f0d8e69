#pragma once
// The recorder's hooks of PointCloud (type_registry.h): encode / decode
// (points (n, 3) float64; normals (n, 3) float64, colors (n, 4) and radii
// (n,) float32 where the cloud has them; selection.vertices (n,) bool where a
// point is selected), the arrays Python writes through numpy views (all of
// them) and assign_array (which also creates normals, colors or radii).
#include "openflipper/core/type_registry.h"

namespace of {

void set_point_cloud_recording_hooks(TypeHooks& hooks);

}  // namespace of

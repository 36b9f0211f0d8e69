#pragma once
// GPU geometry of PointCloud objects (their TypeHooks::gpu): positions and,
// when the cloud has them, normals (the buffer is valid only then) and colors.
#include <memory>

#include "openflipper/render/gpu_geometry.h"

namespace of {

std::shared_ptr<const GpuGeometryBuilder> point_cloud_gpu();

}  // namespace of

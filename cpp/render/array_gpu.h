#pragma once
// GPU geometry from plain arrays: for types that say what to draw as
// arrays (types defined in Python hand back numpy arrays), drawn by
// GeometryNode (scenegraph/geometry_node.h). The builder calls the type's
// function whenever the object's topology, geometry, selection or colors
// changed and uploads what it returns.
#include <functional>
#include <memory>

#include "openflipper/core/array.h"
#include "openflipper/render/gpu_geometry.h"

namespace of {

// What an object draws. An absent array is a default NdArray (no bytes).
struct DrawArrays {
    NdArray points;     // (n, 3) float64 or float32: the vertices of everything below
    NdArray lines;      // (m, 2) point indices (int32, int64, uint32), or absent
    NdArray triangles;  // (k, 3) point indices, or absent
    NdArray colors;     // (n, 3) or (n, 4) per point: floats in 0..1 or uint8, or absent
    NdArray normals;    // (n, 3) floats, or absent (then area-weighted from the triangles)
};
using DrawArraysFn = std::function<DrawArrays(const DataObject&)>;

// The builder of a type whose fn says what to draw. Throws InvalidInput,
// naming the type and the array, for a wrong shape, dtype or an index
// outside the points.
std::shared_ptr<const GpuGeometryBuilder> array_gpu(DrawArraysFn fn);

}  // namespace of

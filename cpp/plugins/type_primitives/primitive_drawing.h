#pragma once
// What the primitive objects draw, as plain arrays for the array GPU
// geometry (render/array_gpu.h) and GeometryNode: a plane's rectangle (its
// width along the normal's perpendicular that is x for a normal along z) and
// a sphere's UV tessellation (triangles with their normals and outline /
// grid lines), a camera's frustum, a light's glyph (a star at a point or
// spot light's position, lines along a directional or spot light's
// direction, in the light's color) and a coordinate frame's axes (x red,
// y green, z blue), all in object space.
#include "openflipper/render/array_gpu.h"

namespace of {

constexpr int kSphereSlices = 48, kSphereStacks = 24;
constexpr double kLightGlyphSize = 0.25;  // object units

DrawArrays primitive_draw_arrays(const DataObject& obj);

}  // namespace of

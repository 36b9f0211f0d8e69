#pragma once
// The selector of the primitive objects: they are picked as they are drawn
// (primitive_drawing.h): a plane's or sphere's triangles under the click,
// or the nearest of their lines and of a camera's frustum, a light's glyph
// or a frame's axes within kArrayPickRadiusPx pixels (front-most on ties).
// They have no elements to select: view.pick and the app's object picking
// find them, scene.select refuses them naming the type.
#include <memory>

#include "openflipper/selection/selector.h"

namespace of {

std::shared_ptr<const sel::Selector> primitive_selector();

}  // namespace of

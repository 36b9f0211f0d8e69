#pragma once
// The core's own renderer, "basic" (OpenGL 3.3 core): the render-object
// path of the base class without per-face storage buffers, so it runs on
// any context the backend accepts. It keeps a view usable when no renderer
// plug-in loads, or when a viewport's renderer is missing or refused by the
// context (View falls back to it with a warning). Surfaces are lit
// (flat / smooth), lines and points drawn; face colors and face selections,
// which need OpenGL 4.3 storage buffers, are left out.
#include <memory>

#include "openflipper/render/renderer.h"

namespace of {

constexpr const char* kBasicRenderer = "basic";

std::unique_ptr<Renderer> make_basic_renderer();

}  // namespace of

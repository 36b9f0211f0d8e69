#pragma once
// Offscreen pass targets and full-screen programs of multi-pass rendering
// (order-independent transparency, stereo compositing). A view makes its
// renderer per frame, so the targets are kept here across frames, by name.
#include <string>
#include <vector>

#include "openflipper/render/backend.h"
#include "openflipper/render/shader_cache.h"

namespace of {

// The pass target called `name`, of the given size and attachments; made
// again when the size, the formats or the backend change.
TargetHandle pass_target(Backend& b, const std::string& name, int width, int height, const std::vector<TextureFormat>& formats);

// The vertex shader of draw_fullscreen: one triangle over the viewport.
extern const char* const kFullscreenVertex;

// Binds the program of `fragment` (compiled once under `key`), its samplers
// u_tex0 .. u_tex<samplers - 1> reading units 0, 1, ...; fragment shaders read texels at gl_FragCoord.
ProgramHandle fullscreen_program(Backend& b, ShaderCache& shaders, const std::string& key, const std::string& fragment, int samplers);

}  // namespace of

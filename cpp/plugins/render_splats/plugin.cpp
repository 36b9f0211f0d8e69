// render_splats: implements "Renderer" (OpenGL 3.3 core). "splats": point
// clouds as surface-aligned splats with weighted blending and a
// normalization pass, round world-sized sprites without normals
// (splat_renderer.h); everything else as by "shaded".
#include "openflipper/core/plugin_api.h"
#include "splat_renderer.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Point clouds as surface splats (visibility, weighted attribute and normalization passes)";
    ctx.info().interfaces = {"Renderer"};
    of::splats::SplatRenderer::register_modifier();
    of::register_renderer("splats", [] { return std::make_unique<of::splats::SplatRenderer>(); });
    ctx.on_shutdown([] { of::unregister_renderer("splats"); });
}

}  // namespace

OF_PLUGIN(init)

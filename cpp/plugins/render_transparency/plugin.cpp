// render_transparency: implements "Renderer" (OpenGL 4.3 core). Two
// order-independent transparency renderers for objects whose opacity is
// below 1 (obj.opacity): "dual_depth_peeling", exact (dual_depth_peeling.h),
// and "weighted_oit", one pass and approximate within a stated bound
// (weighted_oit.h). Opaque objects are drawn once, as by "shaded".
#include "dual_depth_peeling.h"
#include "openflipper/core/plugin_api.h"
#include "weighted_oit.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Order-independent transparency: dual depth peeling (exact) and weighted blended OIT";
    ctx.info().interfaces = {"Renderer"};
    of::transparency::DualDepthPeeling::register_modifier();
    of::transparency::WeightedOit::register_modifier();
    of::register_renderer("dual_depth_peeling", [] { return std::make_unique<of::transparency::DualDepthPeeling>(); });
    of::register_renderer("weighted_oit", [] { return std::make_unique<of::transparency::WeightedOit>(); });
    ctx.on_shutdown([] {
        of::unregister_renderer("dual_depth_peeling");
        of::unregister_renderer("weighted_oit");
    });
}

}  // namespace

OF_PLUGIN(init)

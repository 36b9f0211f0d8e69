#pragma once
// Dual depth peeling (Bavoil & Myers, "Order Independent Transparency with
// Dual Depth Peeling", NVIDIA 2008): opaque objects are drawn once; then a
// depth pass finds each pixel's nearest and farthest translucent fragment
// (min/max blending of (-z, z)), and every peel pass composites the front
// layer front-to-back and the back layer back-to-front (over the opaque
// image), peeling two layers per pass. Exact for any submission order up to
// 16-bit float rounding; coplanar translucent fragments count as one layer.
// Options: "passes" (most peel passes, 0: until done, at most 64) and
// "occlusion_query" (1: stop when a pass finds no back layer; 0: always run
// "passes"). FrameStats::passes counts the peel passes (the depth pass is one more).
#include "openflipper/render/renderer.h"

namespace of::transparency {

class DualDepthPeeling : public Renderer {
public:
    std::string name() const override { return "dual_depth_peeling"; }
    std::vector<std::string> option_names() const override { return {"passes", "occlusion_query"}; }
    static void register_modifier();  // the "dual_depth_peel" shader modifier

protected:
    void draw_frame(Frame& f, std::vector<RenderObject>& sorted) override;
};

}  // namespace of::transparency

#pragma once
// Surface splatting of point clouds (after Botsch, Hornung, Zwicker and
// Kobbelt, "High-quality surface splatting on today's GPUs", 2005): every
// point is a disc in the plane through it normal to its normal, of its
// radius, drawn as a point sprite whose fragments cast the pixel's ray onto
// the disc (the disc's perspective image: an ellipse; the ray's hit gives the
// exact depth). Three passes: visibility (the discs' depth pushed back by
// depth_offset radii, into the view's depth buffer), attributes (the lit
// colors and window depths of the discs within that offset of the nearest,
// weighted by exp(-2 r^2) and summed in a float target), normalization (sums
// divided by the weight: the color, and the depth written to the view).
// Clouds without normals get round sprites of the same radius in world
// units (discs facing the eye, shaded as spheres). Radii: the cloud's own,
// else the distance to the k-th nearest neighbour (estimate_point_radii,
// cached with the cloud's GPU buffers until its geometry changes).
// Objects other than point clouds are drawn as by "shaded".
// Options: "k" (neighbours for estimated radii, 1..64, default 8),
// "radius_scale" (multiplies every radius, > 0, default 1), "depth_offset"
// (visibility offset in radii, >= 0, default 0.5).
// Sprites are bounded by the driver's largest point size (llvmpipe: 255
// pixels): splats that would be larger on screen are cut to it.
#include "openflipper/render/renderer.h"

namespace of::splats {

class SplatRenderer : public Renderer {
public:
    std::string name() const override { return "splats"; }
    int required_gl_version() const override { return 33; }
    std::vector<std::string> option_names() const override { return {"k", "radius_scale", "depth_offset"}; }
    static void register_modifier();  // the "splat" shader modifier

protected:
    void draw_frame(Frame& f, std::vector<RenderObject>& sorted) override;
};

}  // namespace of::splats

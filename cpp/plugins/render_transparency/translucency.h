#pragma once
// What both order-independent renderers do to a frame's objects: split off
// the translucent ones and turn them into layers of their passes.
#include <vector>

#include "openflipper/render/shader_cache.h"
#include "openflipper/scenegraph/render_object.h"

namespace of::transparency {

// Moves the translucent objects that draw color in the scene layer out of
// `objects` (which keeps the opaque ones, in their order) and returns them.
inline std::vector<RenderObject> take_translucent(std::vector<RenderObject>& objects) {
    std::vector<RenderObject> opaque, translucent;
    for (RenderObject& ro : objects) {
        bool peel = ro.translucent && ro.state.color_write && ro.layer == Layer::Scene && ro.count != 0;
        (peel ? translucent : opaque).push_back(std::move(ro));
    }
    objects = std::move(opaque);
    return translucent;
}

// Makes a translucent object one layer of an order-independent pass: its
// shader gets `modifier` (the program is resolved again), unit 0 keeps the
// object's own texture and units 1 .. n_units - 1 are left for the pass's
// inputs; no depth test or writes (the modifier compares depths itself), no
// culling, blended with `blend`.
inline void make_layer(RenderObject& ro, const char* modifier, BlendFunc blend, ShaderCache& shaders, size_t n_units) {
    ro.shader.modifiers.push_back(modifier);
    ro.program = shaders.get(ro.shader);
    ro.textures.resize(1);
    ro.textures.resize(n_units);
    ro.state.depth_test = false;
    ro.state.depth_write = false;
    ro.state.cull_back = false;
    ro.state.blend = true;
    ro.state.blend_func = blend;
}

}  // namespace of::transparency

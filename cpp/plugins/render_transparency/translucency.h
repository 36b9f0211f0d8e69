#pragma once
// The split of a frame's objects that both order-independent renderers make.
#include <vector>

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

}  // namespace of::transparency

#pragma once
// The state of a filled-faces pass shared by every node that draws faces:
// hidden line draws the faces into depth only, and faces drawn under lines
// are pushed back so the lines win the depth test.
#include "openflipper/scenegraph/render_object.h"

namespace of {

inline void set_fill_pass_state(RenderObject& ro, bool fill, bool lines) {
    if (!fill) {  // hidden line: depth only
        ro.shader = ShaderDesc{};
        ro.shader.shading = "unlit";
        ro.state.color_write = false;
        ro.translucent = false;  // depth only, whatever the opacity
        ro.state.blend = false;
        ro.state.depth_write = true;
    }
    if (lines) {
        ro.state.polygon_offset = true;
        ro.state.offset_factor = 1.0f;
        ro.state.offset_units = 1.0f;
    }
}

}  // namespace of

#include "openflipper/render/sort_key.h"

#include <algorithm>

namespace of::sort_key {

uint64_t make(const RenderObject& ro, float depth01) {
    auto field = [](uint64_t v, int shift, int bits) { return (std::min<uint64_t>(v, (uint64_t(1) << bits) - 1)) << shift; };
    double d = std::clamp(double(depth01), 0.0, 1.0);
    uint64_t key = field(uint64_t(ro.layer), kLayerShift, kLayerBits) | field(ro.translucent ? 1 : 0, kTranslucentShift, kTranslucentBits) |
                   field(ro.priority, kPriorityShift, kPriorityBits);
    uint64_t tex = ro.textures.empty() ? 0 : ro.textures[0].id;
    if (ro.translucent) {
        uint64_t far_first = uint64_t((1.0 - d) * double((1u << kProgramBits) - 1));
        key |= field(far_first, kProgramShift, kProgramBits) | field(tex, kTextureShift, kTextureBits) |
               field(ro.program.id, kDepthShift, kDepthBits);
    } else {
        uint64_t near_first = uint64_t(d * double((1u << kDepthBits) - 1));
        key |= field(ro.program.id, kProgramShift, kProgramBits) | field(tex, kTextureShift, kTextureBits) |
               field(near_first, kDepthShift, kDepthBits);
    }
    return key;
}

}  // namespace of::sort_key

#pragma once
// Weighted blended order-independent transparency (McGuire & Bavoil,
// "Weighted Blended Order-Independent Transparency", JCGT 2013): opaque
// objects drawn once, translucent ones in one pass into a sum of
// weighted premultiplied colors and a product of (1 - alpha), then one
// compositing pass. Independent of submission order. The coverage
// (1 - prod(1 - a_i)) is exact; the color is a weighted mean of the layers'
// colors where exact compositing takes a transmittance-weighted mean, so
// per channel |result - exact| <= (1 - prod(1 - a_i)) * (max_i c_i - min_i c_i):
// exact for one layer or layers of one color. Weights: the paper's eq. (9)
// on the eye-space distance.
#include "openflipper/render/renderer.h"

namespace of::transparency {

class WeightedOit : public Renderer {
public:
    std::string name() const override { return "weighted_oit"; }
    static void register_modifier();  // the "weighted_oit" shader modifier

protected:
    void draw_frame(Frame& f, std::vector<RenderObject>& sorted) override;
};

}  // namespace of::transparency

#pragma once
// Stereo outputs of a viewport: both eyes side by side or top and bottom
// (each eye in its half, at the half's aspect), or an anaglyph composed of
// the two eyes' images: red from the left eye and green and blue from the
// right (red/cyan), or Dubois' least-squares red/cyan matrices (E. Dubois,
// "A projection method to generate anaglyph stereo images", ICASSP 2001)
// applied to the displayed RGB values and clamped. The eyes' cameras are
// Camera::for_eye (off-axis frusta, camera.h).
#include <array>
#include <string>

#include "openflipper/render/backend.h"
#include "openflipper/render/shader_cache.h"
#include "openflipper/scenegraph/viewport.h"

namespace of {

enum class StereoMode : uint8_t { Off, Anaglyph, AnaglyphDubois, SideBySide, TopBottom };

// "off", "anaglyph", "anaglyph_dubois", "side_by_side", "top_bottom"; throws InvalidInput listing them.
StereoMode parse_stereo_mode(const std::string& name);
const char* stereo_mode_name(StereoMode m);

// Where each eye is drawn in a viewport: the halves (side by side: left, right;
// top and bottom: top, bottom), or the whole viewport for both (anaglyph, off).
std::array<ViewportRect, 2> stereo_eye_rects(StereoMode m, const ViewportRect& r);

// Row-major 3x3 matrices on RGB: output = clamp(left * rgb_left + right * rgb_right).
struct AnaglyphMatrices {
    std::array<float, 9> left, right;
};
AnaglyphMatrices anaglyph_matrices(StereoMode m);  // red/cyan unless m is AnaglyphDubois

// Draws the anaglyph of two eye images (textures of the target's size) into the viewport r of `target`.
void compose_anaglyph(Backend& b, ShaderCache& shaders, TargetHandle target, const ViewportRect& r, TextureHandle left,
                      TextureHandle right, const AnaglyphMatrices& m);

}  // namespace of

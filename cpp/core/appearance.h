#pragma once
// How an object looks, independent of its data: an optional base color, an
// opacity, an optional line color and a line width (its wireframe), and an optional texture image (mapped through the mesh's vertex
// texture coordinates); render state for its subtree (point size, depth
// test, back-face culling: set ones override what a group above set); and
// whether its bounding box and coordinate axes are shown. The scene graph
// turns it into material, texture, state, bounding-box and coordinate-system
// nodes; an opacity below 1 makes the object's render objects translucent.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace of {

struct TextureImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top first, 4 bytes per texel
    uint64_t serial = next_serial();  // identifies this image in GPU caches (addresses get reused)

    static uint64_t next_serial() {
        static std::atomic<uint64_t> n{0};
        return ++n;
    }
};

struct Appearance {
    std::optional<std::array<float, 4>> base_color;  // RGBA in 0..1; the renderer's default when empty
    std::shared_ptr<const TextureImage> texture;     // shown in the "textured" draw mode
    float opacity = 1.0f;                            // 0..1, multiplies the base color's alpha
    std::optional<std::array<float, 4>> line_color;  // wireframe / hidden-line lines, alpha their opacity; the default when empty
    float line_width = 1.0f;                         // pixels
    std::optional<float> point_size;                 // pixels, of points drawn in its subtree; inherited when empty
    std::optional<bool> depth_test;                  // false: its subtree draws over what lies in front; inherited when empty
    std::optional<bool> backface_culling;            // true: faces turned away are not drawn; inherited when empty
    bool show_bounding_box = false;                  // its box (a group's: its subtree's), in its own coordinates
    bool show_coordsys = false;                      // its x, y, z axes (red, green, blue) at its origin
};

}  // namespace of

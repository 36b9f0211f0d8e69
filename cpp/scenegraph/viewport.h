#pragma once
// Viewport layouts: 1, 2 side by side, 2 stacked, or 4 viewports. Rects are
// in pixels with (0, 0) the top-left corner of the image, y down.
#include <string>
#include <vector>

namespace of {

enum class Layout { Single, Horizontal, Vertical, Quad };  // Horizontal: left | right; Vertical: top / bottom

struct ViewportRect {
    int x = 0, y = 0, width = 0, height = 0;
};

// The viewport rects of a layout over a width x height image, in reading order.
std::vector<ViewportRect> layout_viewports(Layout layout, int width, int height);
Layout parse_layout(const std::string& name);  // "single", "horizontal", "vertical", "quad"; throws InvalidInput
const char* layout_name(Layout layout);

}  // namespace of

#include "openflipper/scenegraph/viewport.h"

#include "openflipper/core/errors.h"

namespace of {

std::vector<ViewportRect> layout_viewports(Layout layout, int w, int h) {
    int w0 = w / 2, h0 = h / 2;
    switch (layout) {
        case Layout::Single: return {{0, 0, w, h}};
        case Layout::Horizontal: return {{0, 0, w0, h}, {w0, 0, w - w0, h}};
        case Layout::Vertical: return {{0, 0, w, h0}, {0, h0, w, h - h0}};
        case Layout::Quad: return {{0, 0, w0, h0}, {w0, 0, w - w0, h0}, {0, h0, w0, h - h0}, {w0, h0, w - w0, h - h0}};
    }
    return {};
}

Layout parse_layout(const std::string& n) {
    if (n == "single" || n == "1") return Layout::Single;
    if (n == "horizontal") return Layout::Horizontal;
    if (n == "vertical") return Layout::Vertical;
    if (n == "quad" || n == "4") return Layout::Quad;
    throw InvalidInput("unknown layout '" + n + "' (valid: single, horizontal, vertical, quad)");
}

const char* layout_name(Layout l) {
    switch (l) {
        case Layout::Single: return "single";
        case Layout::Horizontal: return "horizontal";
        case Layout::Vertical: return "vertical";
        case Layout::Quad: return "quad";
    }
    return "?";
}

}  // namespace of

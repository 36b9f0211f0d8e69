#include "openflipper/scenegraph/draw_mode.h"

#include <sstream>

#include "openflipper/core/errors.h"

namespace of {
namespace {
const std::vector<std::pair<std::string, DrawMode>>& table() {
    static const std::vector<std::pair<std::string, DrawMode>> t = {
        {"points", DrawMode::Points},          {"wireframe", DrawMode::Wireframe},
        {"hidden_line", DrawMode::HiddenLine}, {"flat", DrawMode::Flat},
        {"smooth", DrawMode::Smooth},          {"vertex_colors", DrawMode::VertexColors},
        {"face_colors", DrawMode::FaceColors}, {"textured", DrawMode::Textured},
        {"selection", DrawMode::SelectionOverlay},
        // Modes of types defined by control points (B-splines, Bezier patches); their
        // nodes look the bits up by name (parse_draw_mode), so the enum stays the core's.
        {"control_net", DrawMode(1u << 9)},    // the control polygon / net as lines
        {"control_points", DrawMode(1u << 10)},  // the control points, selected ones highlighted
        {"knots", DrawMode(1u << 11)}};          // markers at the knots' points
    return t;
}
}  // namespace

const std::vector<std::string>& draw_mode_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (auto& [k, v] : table()) n.push_back(k);
        return n;
    }();
    return names;
}

DrawMode parse_draw_mode(const std::string& text) {
    DrawMode m = DrawMode::None;
    std::stringstream ss(text);
    std::string part;
    while (std::getline(ss, part, '+')) {
        bool found = false;
        for (auto& [k, v] : table())
            if (k == part) {
                m = m | v;
                found = true;
            }
        if (!found) {
            std::string valid;
            for (auto& n : draw_mode_names()) valid += (valid.empty() ? "" : ", ") + n;
            throw InvalidInput("unknown draw mode '" + part + "' (valid: " + valid + "; combine with '+')");
        }
    }
    if (m == DrawMode::None) throw InvalidInput("empty draw mode");
    return m;
}

std::string draw_mode_to_string(DrawMode m) {
    std::string s;
    for (auto& [k, v] : table())
        if (has(m, v)) s += (s.empty() ? "" : "+") + k;
    return s;
}

}  // namespace of

#pragma once
// Draw modes: a bitmask a node draws itself for (classical interface) and
// a view asks for. Names are "points", "wireframe", ... joined by '+'.
// A type may register modes of its own ("cells_shrunk"): they take the
// free bits above the built-in ones and parse like them.
#include <cstdint>
#include <string>
#include <vector>

namespace of {

enum class DrawMode : uint32_t {
    None = 0,
    Points = 1u << 0,
    Wireframe = 1u << 1,
    HiddenLine = 1u << 2,
    Flat = 1u << 3,
    Smooth = 1u << 4,
    VertexColors = 1u << 5,
    FaceColors = 1u << 6,
    Textured = 1u << 7,
    SelectionOverlay = 1u << 8,  // highlight selected faces on top of the others
};

constexpr DrawMode operator|(DrawMode a, DrawMode b) { return DrawMode(uint32_t(a) | uint32_t(b)); }
constexpr bool has(DrawMode set, DrawMode m) { return (uint32_t(set) & uint32_t(m)) != 0; }

std::vector<std::string> draw_mode_names();              // the single-mode names, registered ones last
const std::vector<std::string>& builtin_draw_mode_names();  // the single-mode names of the built-in modes
// The mode named `name`, registered on first use (the same bit for the same
// name); throws InvalidInput for a name with '+' or an empty one, and when
// the free bits are used up.
DrawMode register_draw_mode(const std::string& name);
DrawMode parse_draw_mode(const std::string& text);       // "smooth+wireframe"; throws InvalidInput listing valid names
std::string draw_mode_to_string(DrawMode m);

}  // namespace of

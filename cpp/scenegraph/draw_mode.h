#pragma once
// Draw modes: a bitmask a node draws itself for (classical interface) and
// a view asks for. Names are "points", "wireframe", ... joined by '+'.
// The standard modes have fixed bits; a type with modes of its own
// ("bone_lines") registers their names, which take the free bits.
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

const std::vector<std::string>& standard_draw_mode_names();  // the modes with fixed bits
std::vector<std::string> draw_mode_names();                 // every single-mode name, registered ones last
// The bit of a type's own mode, registering the name the first time (the
// same bit for every later call). Throws InvalidInput for a name that is
// not lower-case letters, digits and '_', or when all 32 bits are taken.
DrawMode register_draw_mode(const std::string& name);
DrawMode parse_draw_mode(const std::string& text);       // "smooth+wireframe"; throws InvalidInput listing valid names
std::string draw_mode_to_string(DrawMode m);

}  // namespace of

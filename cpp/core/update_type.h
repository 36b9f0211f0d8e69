#pragma once
// UpdateType: a bitmask saying what changed on an object, so that caches,
// GPU buffers and BVHs rebuild only what is stale.
#include <cstdint>
#include <string>

namespace of {

enum class UpdateType : uint32_t {
    None = 0,
    Geometry = 1u << 0,    // positions (and so normals, bbox)
    Topology = 1u << 1,    // connectivity; implies everything per-element
    Selection = 1u << 2,
    Color = 1u << 3,
    Texture = 1u << 4,
    Visibility = 1u << 5,
    Transform = 1u << 6,
    Name = 1u << 7,
    Normals = 1u << 8,
    Flags = 1u << 9,       // target / source flags
    Parent = 1u << 10,     // the parent group (regrouping)
    All = 0xffffffffu,
};

constexpr UpdateType operator|(UpdateType a, UpdateType b) {
    return UpdateType(uint32_t(a) | uint32_t(b));
}
constexpr UpdateType operator&(UpdateType a, UpdateType b) {
    return UpdateType(uint32_t(a) & uint32_t(b));
}
constexpr bool any(UpdateType t) { return uint32_t(t) != 0; }
constexpr bool touches(UpdateType t, UpdateType what) { return any(t & what); }

// "GEOMETRY|SELECTION" style names, for logs and the script log.
std::string update_type_names(UpdateType t);

}  // namespace of

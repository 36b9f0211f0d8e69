#include "openflipper/core/update_type.h"

#include <utility>

namespace of {

std::string update_type_names(UpdateType t) {
    if (t == UpdateType::All) return "ALL";
    if (t == UpdateType::None) return "NONE";
    static const std::pair<UpdateType, const char*> names[] = {
        {UpdateType::Geometry, "GEOMETRY"}, {UpdateType::Topology, "TOPOLOGY"},
        {UpdateType::Selection, "SELECTION"}, {UpdateType::Color, "COLOR"},
        {UpdateType::Texture, "TEXTURE"},   {UpdateType::Visibility, "VISIBILITY"},
        {UpdateType::Transform, "TRANSFORM"}, {UpdateType::Name, "NAME"},
        {UpdateType::Normals, "NORMALS"},
        {UpdateType::Flags, "FLAGS"},       {UpdateType::Parent, "PARENT"}};
    std::string out;
    for (auto& [bit, name] : names) {
        if (touches(t, bit)) out += (out.empty() ? "" : "|") + std::string(name);
    }
    return out;
}

}  // namespace of

#include "openflipper/scenegraph/draw_mode.h"

#include <mutex>
#include <sstream>
#include <utility>

#include "openflipper/core/errors.h"
#include "openflipper/core/type_registry.h"

namespace of {
namespace {

using Table = std::vector<std::pair<std::string, DrawMode>>;

const Table& standard() {
    static const Table t = {
        {"points", DrawMode::Points},          {"wireframe", DrawMode::Wireframe},
        {"hidden_line", DrawMode::HiddenLine}, {"flat", DrawMode::Flat},
        {"smooth", DrawMode::Smooth},          {"vertex_colors", DrawMode::VertexColors},
        {"face_colors", DrawMode::FaceColors}, {"textured", DrawMode::Textured},
        {"selection", DrawMode::SelectionOverlay}};
    return t;
}

// The standard modes followed by the registered ones.
struct Modes {
    std::mutex mutex;
    Table table = standard();
};

Modes& modes() {
    static Modes m;
    return m;
}

Table snapshot() {
    Modes& m = modes();
    std::lock_guard lock(m.mutex);
    return m.table;
}

// Registers the modes every type in the type table lists (a type's list is its registration).
void register_type_modes() {
    TypeRegistry& types = TypeRegistry::instance();
    for (const std::string& type : types.names())
        for (const std::string& name : types.get(type).hooks.draw_modes) {
            try {
                register_draw_mode(name);
            } catch (const InvalidInput&) {
                // a malformed name: that type's node refuses it, naming it (TypeDrawModes::parse)
            }
        }
}

bool known(const Table& table, const std::string& name) {
    for (auto& [k, v] : table)
        if (k == name) return true;
    return false;
}

}  // namespace

const std::vector<std::string>& standard_draw_mode_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (auto& [k, v] : standard()) n.push_back(k);
        return n;
    }();
    return names;
}

std::vector<std::string> draw_mode_names() {
    register_type_modes();
    std::vector<std::string> n;
    for (auto& [k, v] : snapshot()) n.push_back(k);
    return n;
}

DrawMode register_draw_mode(const std::string& name) {
    bool valid = !name.empty();
    for (char c : name) valid = valid && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
    if (!valid) throw InvalidInput("draw mode name '" + name + "' must be lower-case letters, digits and '_'");
    Modes& m = modes();
    std::lock_guard lock(m.mutex);
    uint32_t used = 0;
    for (auto& [k, v] : m.table) {
        if (k == name) return v;
        used |= uint32_t(v);
    }
    if (used == ~0u) throw InvalidInput("cannot register draw mode '" + name + "': all 32 draw mode bits are taken");
    uint32_t bit = 1;
    while (used & bit) bit <<= 1;
    m.table.emplace_back(name, DrawMode(bit));
    return DrawMode(bit);
}

DrawMode parse_draw_mode(const std::string& text) {
    Table table = snapshot();
    std::stringstream names(text);
    for (std::string part; std::getline(names, part, '+');)
        if (!known(table, part)) {  // a mode of a type registered since
            register_type_modes();
            table = snapshot();
            break;
        }
    DrawMode m = DrawMode::None;
    std::stringstream ss(text);
    std::string part;
    while (std::getline(ss, part, '+')) {
        bool found = false;
        for (auto& [k, v] : table)
            if (k == part) {
                m = m | v;
                found = true;
            }
        if (!found) {
            std::string valid;
            for (auto& [k, v] : table) valid += (valid.empty() ? "" : ", ") + k;
            throw InvalidInput("unknown draw mode '" + part + "' (valid: " + valid + "; combine with '+')");
        }
    }
    if (m == DrawMode::None) throw InvalidInput("empty draw mode");
    return m;
}

std::string draw_mode_to_string(DrawMode m) {
    std::string s;
    for (auto& [k, v] : snapshot())
        if (has(m, v)) s += (s.empty() ? "" : "+") + k;
    return s;
}

}  // namespace of

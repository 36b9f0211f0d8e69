#include "openflipper/scenegraph/draw_mode.h"

#include <mutex>
#include <sstream>

#include "openflipper/core/errors.h"

namespace of {
namespace {
constexpr uint32_t kFirstFreeBit = 9;  // after SelectionOverlay

std::mutex& table_mutex() {
    static std::mutex m;
    return m;
}

// Built-in modes, then registered ones (guarded by table_mutex; entries are only appended).
std::vector<std::pair<std::string, DrawMode>>& table() {
    static std::vector<std::pair<std::string, DrawMode>> t = {
        {"points", DrawMode::Points},          {"wireframe", DrawMode::Wireframe},
        {"hidden_line", DrawMode::HiddenLine}, {"flat", DrawMode::Flat},
        {"smooth", DrawMode::Smooth},          {"vertex_colors", DrawMode::VertexColors},
        {"face_colors", DrawMode::FaceColors}, {"textured", DrawMode::Textured},
        {"selection", DrawMode::SelectionOverlay}};
    return t;
}
size_t table_builtin_count() { return kFirstFreeBit; }
}  // namespace

std::vector<std::string> draw_mode_names() {
    std::lock_guard lock(table_mutex());
    std::vector<std::string> n;
    for (auto& [k, v] : table()) n.push_back(k);
    return n;
}

const std::vector<std::string>& builtin_draw_mode_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n = draw_mode_names();
        n.resize(table_builtin_count());
        return n;
    }();
    return names;
}

DrawMode register_draw_mode(const std::string& name) {
    if (name.empty() || name.find('+') != std::string::npos)
        throw InvalidInput("draw mode name '" + name + "' must be non-empty and without '+'");
    std::lock_guard lock(table_mutex());
    auto& t = table();
    for (auto& [k, v] : t)
        if (k == name) return v;
    const uint32_t bit = kFirstFreeBit + uint32_t(t.size() - table_builtin_count());
    if (bit >= 32) throw InvalidInput("cannot register draw mode '" + name + "': all 32 draw mode bits are taken");
    t.emplace_back(name, DrawMode(1u << bit));
    return t.back().second;
}

DrawMode parse_draw_mode(const std::string& text) {
    DrawMode m = DrawMode::None;
    std::lock_guard lock(table_mutex());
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
            for (auto& [n, v] : table()) valid += (valid.empty() ? "" : ", ") + n;
            throw InvalidInput("unknown draw mode '" + part + "' (valid: " + valid + "; combine with '+')");
        }
    }
    if (m == DrawMode::None) throw InvalidInput("empty draw mode");
    return m;
}

std::string draw_mode_to_string(DrawMode m) {
    std::lock_guard lock(table_mutex());
    std::string s;
    for (auto& [k, v] : table())
        if (has(m, v)) s += (s.empty() ? "" : "+") + k;
    return s;
}

}  // namespace of

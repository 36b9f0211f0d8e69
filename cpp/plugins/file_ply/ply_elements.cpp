#include "openflipper/plugins/file_ply/ply_elements.h"

#include "openflipper/plugins/file_common/fresh_pages.h"

namespace of::io {

namespace {

// Scale that maps an integer color type to 0..1 (floats are taken as is).
double color_scale(PlyType t) {
    switch (t) {
        case PlyType::UInt8:
        case PlyType::Int8: return 1.0 / 255.0;
        case PlyType::UInt16:
        case PlyType::Int16: return 1.0 / 65535.0;
        case PlyType::Float32:
        case PlyType::Float64: return 1.0;
        default: return 1.0 / 255.0;
    }
}

int color_component(const std::string& n) {
    if (n == "red" || n == "diffuse_red" || n == "r") return 0;
    if (n == "green" || n == "diffuse_green" || n == "g") return 1;
    if (n == "blue" || n == "diffuse_blue" || n == "b") return 2;
    if (n == "alpha" || n == "diffuse_alpha" || n == "a") return 3;
    return -1;
}

// v sized n and filled with value, huge pages asked for before the first write.
template <class V, class T>
void fresh(V& v, size_t n, T value) {
    v.reserve(n);
    memory::advise_huge_pages(v.data(), n * sizeof(T));
    v.assign(n, value);
}

}  // namespace

std::vector<PlyTarget> prepare_vertex_targets(const PlyElement& e, PlyData& data) {
    const size_t n = size_t(e.count);
    MeshArrays& m = data.mesh;
    std::vector<PlyTarget> t(e.properties.size());
    auto has = [&](std::initializer_list<const char*> names) {
        for (auto* s : names)
            if (e.find(s) >= 0) return true;
        return false;
    };
    if (e.find("x") >= 0 && e.find("y") >= 0 && e.find("z") >= 0) {
        grow_points_fresh(m.points, n);  // every row stores x, y, z
    } else {
        m.points.assign(3 * n, 0.0);
    }
    if (has({"nx", "ny", "nz"})) fresh(m.vertex_normals, 3 * n, 0.0);
    bool colors = false;
    for (auto& p : e.properties)
        if (!p.is_list && color_component(p.name) >= 0) colors = true;
    if (colors) fresh(m.vertex_colors, 4 * n, 1.0f);
    if (has({"u", "s", "texture_u", "texture_s"})) fresh(m.vertex_texcoords, 2 * n, 0.0f);
    if (has({"radius"})) fresh(data.radii, n, 0.0f);
    if (n == 0) return t;  // no rows to store (and offsets from the arrays' null data would be undefined)
    for (size_t i = 0; i < e.properties.size(); ++i) {
        const auto& p = e.properties[i];
        if (p.is_list) continue;
        const std::string& s = p.name;
        if (s == "x" || s == "y" || s == "z") t[i] = {m.points.data() + (s[0] - 'x'), nullptr, 3, 1.0};
        else if (s == "nx" || s == "ny" || s == "nz") t[i] = {m.vertex_normals.data() + (s[1] - 'x'), nullptr, 3, 1.0};
        else if (int c = color_component(s); c >= 0) t[i] = {nullptr, m.vertex_colors.data() + c, 4, color_scale(p.type)};
        else if (s == "u" || s == "s" || s == "texture_u" || s == "texture_s") t[i] = {nullptr, m.vertex_texcoords.data(), 2, 1.0};
        else if ((s == "v" || s == "t" || s == "texture_v" || s == "texture_t") && !m.vertex_texcoords.empty())
            t[i] = {nullptr, m.vertex_texcoords.data() + 1, 2, 1.0};
        else if (s == "radius") t[i] = {nullptr, data.radii.data(), 1, 1.0};
    }
    return t;
}

std::vector<PlyColorSlot> face_color_slots(const PlyElement& e, int* list) {
    std::vector<PlyColorSlot> t(e.properties.size());
    *list = -1;
    for (size_t i = 0; i < e.properties.size(); ++i) {
        const auto& p = e.properties[i];
        if (p.is_list) {
            if (*list < 0 && (p.name == "vertex_indices" || p.name == "vertex_index")) *list = int(i);
            continue;
        }
        if (int c = color_component(p.name); c >= 0) t[i] = {c, color_scale(p.type)};
    }
    return t;
}

int strip_list(const PlyElement& e) {
    for (size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].is_list && (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
            return int(i);
    return -1;
}

void add_strip_triangles(const std::vector<int64_t>& s, MeshArrays& m) {
    if (m.face_offsets.empty()) m.face_offsets.push_back(0);
    for (size_t k = 0; k + 2 < s.size(); ++k) {
        int64_t a = s[k], b = s[k + 1], c = s[k + 2];
        if (a == b || b == c || a == c) continue;
        if (k % 2) std::swap(a, b);
        m.face_indices.insert(m.face_indices.end(), {uint32_t(a), uint32_t(b), uint32_t(c)});
        m.face_offsets.push_back(uint32_t(m.face_indices.size()));
    }
}

}  // namespace of::io

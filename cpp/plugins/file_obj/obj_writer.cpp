#include <bit>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "openflipper/plugins/file_common/mesh_export.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_obj/obj_io.h"

namespace of::io {

namespace {

// The vt index (0-based) of each face corner, and the distinct vt lines:
// per vertex (vt i belongs to v i) or, at seams, per corner, deduplicated.
struct TexcoordIndex {
    std::vector<float> vt;           // 2 per vt line
    std::vector<uint32_t> of_corner;  // empty: vt index == vertex index
};

TexcoordIndex texcoord_index(const MeshArrays& a) {
    TexcoordIndex t;
    if (!a.vertex_texcoords.empty()) {
        t.vt = a.vertex_texcoords;
        return t;
    }
    std::unordered_map<uint64_t, uint32_t> seen;
    t.of_corner.reserve(a.corner_texcoords.size() / 2);
    for (size_t k = 0; k < a.corner_texcoords.size(); k += 2) {
        const float u = a.corner_texcoords[k], v = a.corner_texcoords[k + 1];
        const uint64_t key = (uint64_t(std::bit_cast<uint32_t>(u)) << 32) | std::bit_cast<uint32_t>(v);
        auto [it, added] = seen.emplace(key, uint32_t(t.vt.size() / 2));
        if (added) t.vt.insert(t.vt.end(), {u, v});
        t.of_corner.push_back(it->second);
    }
    return t;
}

}  // namespace

void write_obj(const DataObject& obj, const std::string& path, const FileOptions&) {
    const MeshArrays a = export_mesh_arrays(obj);
    OutputFile out(path);
    out.put("# openflipper\n");
    const bool colors = !a.vertex_colors.empty();
    for (size_t v = 0; v < a.n_vertices(); ++v) {
        out.put('v');
        for (int k = 0; k < 3; ++k) {
            out.put(' ');
            out.put_real(a.points[3 * v + size_t(k)]);
        }
        if (colors)
            for (int k = 0; k < 3; ++k) {
                out.put(' ');
                out.put_real(a.vertex_colors[4 * v + size_t(k)]);
            }
        out.put('\n');
    }
    const TexcoordIndex t = texcoord_index(a);
    for (size_t i = 0; i < t.vt.size(); i += 2) {
        out.put("vt ");
        out.put_real(t.vt[i]);
        out.put(' ');
        out.put_real(t.vt[i + 1]);
        out.put('\n');
    }
    const bool uv = !t.vt.empty();
    for (size_t f = 0; f < a.n_faces(); ++f) {
        out.put('f');
        for (uint32_t i = a.face_offsets[f]; i < a.face_offsets[f + 1]; ++i) {
            out.put(' ');
            out.put_int(int64_t(a.face_indices[i]) + 1);
            if (uv) {
                out.put('/');
                out.put_int(int64_t(t.of_corner.empty() ? a.face_indices[i] : t.of_corner[i]) + 1);
            }
        }
        out.put('\n');
    }
    out.close();
}

}  // namespace of::io

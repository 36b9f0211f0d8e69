#include <array>
#include <cmath>

#include "openflipper/plugins/file_common/mesh_export.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_stl/stl_io.h"

namespace of::io {

namespace {

using Tri = std::array<std::array<float, 3>, 3>;

std::array<float, 3> normal_of(const Tri& t) {
    const float ux = t[1][0] - t[0][0], uy = t[1][1] - t[0][1], uz = t[1][2] - t[0][2];
    const float vx = t[2][0] - t[0][0], vy = t[2][1] - t[0][1], vz = t[2][2] - t[0][2];
    float n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    const float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0)
        for (float& c : n) c /= l;
    return {n[0], n[1], n[2]};
}

// Calls fn(triangle) for every face, fan-triangulating polygons.
template <class Fn>
void for_each_triangle(const MeshArrays& a, Fn fn) {
    auto pt = [&](uint32_t v) {
        return std::array<float, 3>{float(a.points[3 * v]), float(a.points[3 * v + 1]), float(a.points[3 * v + 2])};
    };
    for (size_t f = 0; f < a.n_faces(); ++f) {
        const uint32_t b = a.face_offsets[f], e = a.face_offsets[f + 1];
        for (uint32_t k = b + 1; k + 1 < e; ++k) fn(Tri{pt(a.face_indices[b]), pt(a.face_indices[k]), pt(a.face_indices[k + 1])});
    }
}

}  // namespace

void write_stl(const DataObject& obj, const std::string& path, const FileOptions& opts) {
    const MeshArrays a = export_mesh_arrays(obj);
    OutputFile out(path);
    if (opts.binary) {
        std::string header = "openflipper binary STL";
        header.resize(80, ' ');
        out.put(header);
        uint32_t n = 0;
        for (size_t f = 0; f < a.n_faces(); ++f) n += a.face_offsets[f + 1] - a.face_offsets[f] - 2;
        out.put_binary(n);
        for_each_triangle(a, [&](const Tri& t) {
            for (float c : normal_of(t)) out.put_binary(c);
            for (auto& p : t)
                for (float c : p) out.put_binary(c);
            out.put_binary(uint16_t(0));
        });
    } else {
        out.put("solid openflipper\n");
        for_each_triangle(a, [&](const Tri& t) {
            out.put("facet normal");
            for (float c : normal_of(t)) {
                out.put(' ');
                out.put_real(c);
            }
            out.put("\n outer loop\n");
            for (auto& p : t) {
                out.put("  vertex");
                for (float c : p) {
                    out.put(' ');
                    out.put_real(c);
                }
                out.put('\n');
            }
            out.put(" endloop\nendfacet\n");
        });
        out.put("endsolid openflipper\n");
    }
    out.close();
}

}  // namespace of::io

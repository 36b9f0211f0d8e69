#include "openflipper/plugins/file_common/mesh_export.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_off/off_io.h"

namespace of::io {

void write_off(const DataObject& obj, const std::string& path, const FileOptions&) {
    const MeshArrays a = export_mesh_arrays(obj);
    const bool vcolors = !a.vertex_colors.empty();
    const bool fcolors = !a.face_colors.empty();
    OutputFile out(path);
    out.put(vcolors ? "COFF\n" : "OFF\n");
    out.put_int(int64_t(a.n_vertices()));
    out.put(' ');
    out.put_int(int64_t(a.n_faces()));
    out.put(" 0\n");
    for (size_t v = 0; v < a.n_vertices(); ++v) {
        for (int k = 0; k < 3; ++k) {
            if (k) out.put(' ');
            out.put_real(a.points[3 * v + size_t(k)]);
        }
        if (vcolors)
            for (int k = 0; k < 4; ++k) {
                out.put(' ');
                out.put_real(a.vertex_colors[4 * v + size_t(k)]);
            }
        out.put('\n');
    }
    for (size_t f = 0; f < a.n_faces(); ++f) {
        out.put_int(int64_t(a.face_offsets[f + 1] - a.face_offsets[f]));
        for (uint32_t i = a.face_offsets[f]; i < a.face_offsets[f + 1]; ++i) {
            out.put(' ');
            out.put_int(a.face_indices[i]);
        }
        if (fcolors)
            for (int k = 0; k < 4; ++k) {
                out.put(' ');
                out.put_real(a.face_colors[4 * f + size_t(k)]);
            }
        out.put('\n');
    }
    out.close();
}

}  // namespace of::io

#include "openflipper/plugins/file_common/mesh_export.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_obj/obj_io.h"

namespace of::io {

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
    for (size_t f = 0; f < a.n_faces(); ++f) {
        out.put('f');
        for (uint32_t i = a.face_offsets[f]; i < a.face_offsets[f + 1]; ++i) {
            out.put(' ');
            out.put_int(int64_t(a.face_indices[i]) + 1);
        }
        out.put('\n');
    }
    out.close();
}

}  // namespace of::io

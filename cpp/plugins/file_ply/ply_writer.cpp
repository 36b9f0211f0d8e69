#include <algorithm>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_common/mesh_export.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_ply/ply_io.h"
#include "openflipper/types/point_cloud.h"

namespace of::io {

namespace {

uint8_t to_byte(float c) { return uint8_t(std::lround(std::clamp(std::isfinite(c) ? c : 0.0f, 0.0f, 1.0f) * 255.0f)); }

// What one PLY file holds; a point cloud is a mesh without faces plus radii.
struct PlyContent {
    MeshArrays a;
    std::vector<float> radii;
    bool faces = false;
};

class PlyWriter {
public:
    PlyWriter(const std::string& path, bool binary) : out_(path), binary_(binary) {}

    void write(const PlyContent& c) {
        const MeshArrays& a = c.a;
        const size_t nv = a.n_vertices();
        out_.put(binary_ ? "ply\nformat binary_little_endian 1.0\n" : "ply\nformat ascii 1.0\n");
        out_.put("comment openflipper\nelement vertex ");
        out_.put_int(int64_t(nv));
        out_.put("\nproperty double x\nproperty double y\nproperty double z\n");
        const bool normals = !a.vertex_normals.empty(), colors = !a.vertex_colors.empty(), radii = !c.radii.empty();
        if (normals) out_.put("property double nx\nproperty double ny\nproperty double nz\n");
        if (colors) out_.put("property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n");
        if (radii) out_.put("property float radius\n");
        size_t max_corners = 0;
        for (size_t f = 0; f < a.n_faces(); ++f) max_corners = std::max<size_t>(max_corners, a.face_offsets[f + 1] - a.face_offsets[f]);
        const bool wide = max_corners > 255;
        const bool fcolors = !a.face_colors.empty();
        if (c.faces) {
            out_.put("element face ");
            out_.put_int(int64_t(a.n_faces()));
            out_.put(wide ? "\nproperty list uint int vertex_indices\n" : "\nproperty list uchar int vertex_indices\n");
            if (fcolors) out_.put("property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n");
        }
        out_.put("end_header\n");
        for (size_t v = 0; v < nv; ++v) {
            begin_row();
            for (int k = 0; k < 3; ++k) real(a.points[3 * v + size_t(k)]);
            if (normals)
                for (int k = 0; k < 3; ++k) real(a.vertex_normals[3 * v + size_t(k)]);
            if (colors)
                for (int k = 0; k < 4; ++k) byte(to_byte(a.vertex_colors[4 * v + size_t(k)]));
            if (radii) real_f(c.radii[v]);
            end_row();
        }
        if (!c.faces) return out_.close();
        for (size_t f = 0; f < a.n_faces(); ++f) {
            begin_row();
            const uint32_t n = a.face_offsets[f + 1] - a.face_offsets[f];
            if (wide)
                count32(n);
            else
                byte(uint8_t(n));
            for (uint32_t i = a.face_offsets[f]; i < a.face_offsets[f + 1]; ++i) index(int32_t(a.face_indices[i]));
            if (fcolors)
                for (int k = 0; k < 4; ++k) byte(to_byte(a.face_colors[4 * f + size_t(k)]));
            end_row();
        }
        out_.close();
    }

private:
    void begin_row() { first_ = true; }
    void end_row() {
        if (!binary_) out_.put('\n');
    }
    void sep() {
        if (!first_) out_.put(' ');
        first_ = false;
    }
    void real(double v) {
        if (binary_) return out_.put_binary(v);
        sep();
        out_.put_real(v);
    }
    void real_f(float v) {
        if (binary_) return out_.put_binary(v);
        sep();
        out_.put_real(v);
    }
    void byte(uint8_t v) {
        if (binary_) return out_.put_binary(v);
        sep();
        out_.put_int(v);
    }
    void count32(uint32_t v) {
        if (binary_) return out_.put_binary(v);
        sep();
        out_.put_int(v);
    }
    void index(int32_t v) {
        if (binary_) return out_.put_binary(v);
        sep();
        out_.put_int(v);
    }

    OutputFile out_;
    bool binary_;
    bool first_ = true;
};

}  // namespace

void write_ply(const DataObject& obj, const std::string& path, const FileOptions& opts) {
    PlyContent c;
    if (auto* pc = as_point_cloud(&obj)) {
        c.a.points = pc->positions();
        c.a.vertex_normals = pc->normals();
        c.a.vertex_colors = pc->colors();
        c.radii = pc->radii();
    } else {
        c.a = export_mesh_arrays(obj);
        c.faces = true;
    }
    PlyWriter(path, opts.binary).write(c);
}

}  // namespace of::io

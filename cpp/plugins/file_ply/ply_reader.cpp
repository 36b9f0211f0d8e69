#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_common/mesh_result.h"
#include "openflipper/plugins/file_ply/ply_elements.h"
#include "openflipper/plugins/file_ply/ply_io.h"

namespace of::io {

namespace {

struct Parsed {
    PlyData data;
    bool has_faces = false;
};

Parsed parse(const std::string& path) {
    InputFile file(path);
    const PlyHeader h = parse_ply_header(path, file.data(), file.size());
    if (h.stray_lines)
        Logger::instance().warning("file_ply", path + ":line " + std::to_string(h.first_stray_line) + ": " +
                                                   std::to_string(h.stray_lines) +
                                                   (h.stray_lines == 1 ? " header line" : " header lines") +
                                                   " with no PLY keyword before the first element read as comments "
                                                   "(as Blender 2.4x writes them), the first: '" + h.first_stray + "'");
    const PlyElement* v = h.find("vertex");
    if (!v) fail_file(path, "no vertex element in the PLY header");
    if (v->find("x") < 0 || v->find("y") < 0 || v->find("z") < 0) fail_file(path, "vertex element lacks x, y or z");
    if (v->count > UINT32_MAX) fail_file(path, "too many vertices (" + std::to_string(v->count) + ")");
    Parsed r;
    if (h.format == PlyFormat::Ascii)
        read_ply_ascii(path, file.data(), file.end(), h, r.data);
    else
        read_ply_binary(path, file.data(), file.end(), h, r.data);
    if (v->count == 0) fail_file(path, "no vertices");
    const PlyElement* f = h.find("face");
    const PlyElement* s = h.find("tristrips");
    r.has_faces = (f && f->count > 0) || (s && s->count > 0);
    return r;
}

}  // namespace

std::unique_ptr<DataObject> read_ply(const std::string& path, const FileOptions& opts) {
    Parsed r = parse(path);  // the file's bytes are freed before the mesh is built
    PlyData& data = r.data;
    if (data.short_faces)
        Logger::instance().warning("file_ply", path + ": " + std::to_string(data.short_faces) +
                                                   " face(s) with fewer than 3 vertices skipped");
    if (r.has_faces && opts.prefer_type != "PointCloud") {
        if (data.mesh.face_offsets.size() == 1) data.mesh.face_offsets.clear();
        LoadRepairs repairs;
        repairs.dropped_faces = data.short_faces;
        return make_mesh_object(std::move(data.mesh), opts, path, "file_ply", data.face_facts, repairs);
    }
    auto pc = point_cloud_from_arrays(std::move(data.mesh));
    pc->radii() = std::move(data.radii);
    return pc;
}

}  // namespace of::io

#include "openflipper/plugins/file_common/mesh_result.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/types/mesh_build.h"

namespace of::io {

std::unique_ptr<PointCloudObject> point_cloud_from_arrays(MeshArrays&& a) {
    auto pc = std::make_unique<PointCloudObject>();
    pc->positions.assign(a.points.begin(), a.points.end());
    pc->normals = std::move(a.vertex_normals);
    pc->colors = std::move(a.vertex_colors);
    pc->selection.assign(pc->size(), 0);
    return pc;
}

std::unique_ptr<DataObject> make_mesh_object(MeshArrays&& a, const FileOptions& opts, const std::string& path,
                                             const std::string& plugin) {
    if (a.n_vertices() == 0) throw FileFormatError(path, "", "no vertices");
    if (opts.prefer_type == "PointCloud") return point_cloud_from_arrays(std::move(a));
    BuildReport report;
    std::unique_ptr<DataObject> obj;
    try {
        obj = build_mesh(a, opts.force_triangles, &report);
    } catch (const InvalidInput& e) {
        throw FileFormatError(path, "", e.what());
    }
    if (report.duplicated_vertices)
        Logger::instance().warning(plugin, path + ": non-manifold input, " + std::to_string(report.duplicated_vertices) +
                                               " vertices duplicated to keep the mesh manifold");
    if (report.skipped_faces)
        Logger::instance().warning(plugin, path + ": " + std::to_string(report.skipped_faces) +
                                               " degenerate faces (fewer than 3 distinct vertices) skipped");
    return obj;
}

}  // namespace of::io

#include "openflipper/plugins/file_common/mesh_result.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/finite_positions.h"
#include "openflipper/core/logger.h"
#include "openflipper/types/mesh_build.h"

namespace of::io {

std::unique_ptr<PointCloudObject> point_cloud_from_arrays(MeshArrays&& a) {
    auto pc = std::make_unique<PointCloudObject>();
    pc->positions() = std::move(a.points);
    pc->normals() = std::move(a.vertex_normals);
    pc->colors() = std::move(a.vertex_colors);
    pc->selection().assign(pc->size(), 0);
    return pc;
}

std::unique_ptr<DataObject> make_mesh_object(MeshArrays&& a, const FileOptions& opts, const std::string& path,
                                             const std::string& plugin, const std::optional<FaceFacts>& known,
                                             const LoadRepairs& by_reader) {
    if (a.n_vertices() == 0) throw FileFormatError(path, "", "no vertices");
    // Real files keep their data; processing waits until the positions are fixed (finite_positions.h).
    if (const std::string problem = positions_problem(a.points.data(), a.n_vertices()); !problem.empty())
        Logger::instance().warning(plugin, path + ": " + problem + "; kept as read, but plug-in functions refuse the "
                                           "object until its positions are finite");
    if (opts.prefer_type == "PointCloud") return point_cloud_from_arrays(std::move(a));
    try {
        // Built on first use; its warnings (split vertices, skipped faces) come then.
        return make_pending_mesh(std::move(a), opts.force_triangles, path, plugin, known, by_reader);
    } catch (const InvalidInput& e) {
        throw FileFormatError(path, "", e.what());
    }
}

}  // namespace of::io

#include "openflipper/plugins/file_common/mesh_result.h"

#include "openflipper/core/errors.h"
#include "openflipper/types/mesh_build.h"

namespace of::io {

std::unique_ptr<PointCloudObject> point_cloud_from_arrays(MeshArrays&& a) {
    auto pc = std::make_unique<PointCloudObject>();
    pc->positions = std::move(a.points);
    pc->normals = std::move(a.vertex_normals);
    pc->colors = std::move(a.vertex_colors);
    pc->selection.assign(pc->size(), 0);
    return pc;
}

std::unique_ptr<DataObject> make_mesh_object(MeshArrays&& a, const FileOptions& opts, const std::string& path,
                                             const std::string& plugin, const std::optional<FaceFacts>& known,
                                             const LoadRepairs& by_reader) {
    if (a.n_vertices() == 0) throw FileFormatError(path, "", "no vertices");
    if (opts.prefer_type == "PointCloud") return point_cloud_from_arrays(std::move(a));
    try {
        // Built on first use; its warnings (split vertices, skipped faces) come then.
        return make_pending_mesh(std::move(a), opts.force_triangles, path, plugin, known, by_reader);
    } catch (const InvalidInput& e) {
        throw FileFormatError(path, "", e.what());
    }
}

}  // namespace of::io

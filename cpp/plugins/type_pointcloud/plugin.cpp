// type_pointcloud: registers the PointCloud data type (positions, normals,
// colors, radii) with its hooks: info, the recorder's encode / decode /
// arrays / assign_array (types/point_cloud_encoding.h), the draw modes "points" and
// "vertex_colors", the scene-graph node (PointCloudNode), GPU geometry and
// the selector (points). Interfaces: Type, Selection. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/point_cloud_gpu.h"
#include "openflipper/scenegraph/node_factory.h"
#include "openflipper/scenegraph/point_cloud_node.h"
#include "openflipper/selection/selectors.h"
#include "openflipper/types/point_cloud.h"
#include "openflipper/types/point_cloud_encoding.h"

namespace {

using namespace of;

ValueDict point_cloud_info(const DataObject& obj) {
    const auto& pc = static_cast<const PointCloudObject&>(obj);
    return {{"vertices", int64_t(pc.size())},
            {"normals", pc.has_normals()},
            {"colors", pc.has_colors()},
            {"radii", pc.has_radii()}};
}

void init(PluginContext& ctx) {
    ctx.info().description = "Point clouds with optional normals, colors and radii";
    ctx.info().interfaces = {"Type", "Selection"};
    TypeInfo t;
    t.name = PointCloudObject::kTypeName;
    t.description = "points with optional normals, colors and radii";
    t.hooks.create = [] { return std::make_unique<PointCloudObject>(); };
    t.hooks.info = point_cloud_info;
    t.hooks.draw_modes = {"points", "vertex_colors"};
    t.hooks.node = node_factory<PointCloudNode>();
    t.hooks.gpu = point_cloud_gpu();
    t.hooks.selector = sel::point_cloud_selector();
    set_point_cloud_recording_hooks(t.hooks);
    ctx.add_type(std::move(t));
}

}  // namespace

OF_PLUGIN(init)

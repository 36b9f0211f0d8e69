// type_pointcloud: registers the PointCloud data type (positions, normals,
// colors, radii). Interfaces: Type. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/types/point_cloud.h"
#include "openflipper/types/point_cloud_encoding.h"

static void init(of::PluginContext& ctx) {
    ctx.info().description = "Point clouds with optional normals, colors and radii";
    ctx.info().interfaces = {"Type"};
    of::TypeInfo t;
    t.name = "PointCloud";
    t.description = "points with optional normals, colors and radii";
    t.hooks.create = [] { return std::make_unique<of::PointCloudObject>(); };
    of::set_point_cloud_recording_hooks(t.hooks);
    ctx.add_type(std::move(t));
}

OF_PLUGIN(init)

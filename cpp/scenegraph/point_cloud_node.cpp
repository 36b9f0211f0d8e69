#include "openflipper/scenegraph/point_cloud_node.h"

namespace of {

void PointCloudNode::emit_object(GeometrySink& sink, const TraversalState& st, DrawMode) const {
    GpuGeometry g = sink.geometry(object());
    if (g.n_vertices == 0) return;
    RenderObject ro = points_object(g, st, true);
    ro.shader.shading = "blinn_phong";  // lit by the normals where the cloud has them, else as small spheres
    if (g.normals.valid()) ro.attribs.push_back({1, g.normals, 3, false});
    sink.add(std::move(ro));
}

}  // namespace of

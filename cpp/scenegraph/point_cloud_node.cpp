#include "openflipper/scenegraph/point_cloud_node.h"

namespace of {

void PointCloudNode::emit_object(GeometrySink& sink, const TraversalState& st, DrawMode) const {
    GpuGeometry g = sink.geometry(object());
    if (g.n_vertices != 0) sink.add(points_object(g, st, true));
}

}  // namespace of

#include "openflipper/scenegraph/geometry_node.h"

namespace of {

void GeometryNode::emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const {
    GpuGeometry g = sink.geometry(object());
    if (g.n_vertices == 0) return;
    const bool faces = g.n_triangle_indices != 0 &&
                       (has(modes, DrawMode::Flat) || has(modes, DrawMode::Smooth) || has(modes, DrawMode::VertexColors));
    if (faces) {
        RenderObject ro = faces_object(g, st, has(modes, DrawMode::Flat));
        if (g.has_vertex_colors) {
            ro.attribs.push_back({2, g.colors, 4, true});
            ro.shader.vertex_colors = true;
        }
        sink.add(std::move(ro));
    }
    if (g.n_edge_indices != 0 && (has(modes, DrawMode::Wireframe) || has(modes, DrawMode::HiddenLine))) {
        RenderObject ro = edges_object(g, st);
        set_line_color(ro, st, faces);
        if (g.has_vertex_colors) {
            ro.attribs.push_back({2, g.colors, 4, true});
            ro.shader.vertex_colors = true;
        }
        sink.add(std::move(ro));
    }
    if (has(modes, DrawMode::Points)) sink.add(points_object(g, st, true));
}

}  // namespace of

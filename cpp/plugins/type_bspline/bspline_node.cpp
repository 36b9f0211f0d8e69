#include "bspline_drawing.h"
#include "bspline_render.h"
#include "openflipper/scenegraph/draw_mode.h"

namespace of {

namespace {

RenderObject lines_part(RenderObject ro, const GpuGeometry& g, uint32_t first, uint32_t count, const Vec4f& color) {
    ro.primitive = Primitive::Lines;
    ro.attribs = {{0, g.positions, 3, false}};
    ro.index_buffer = g.edges;
    ro.first = first;
    ro.count = count;
    ro.shader.shading = "unlit";
    ro.material.base_color = color;
    ro.state.depth_func = DepthFunc::LessEqual;
    ro.priority = 1;
    return ro;
}

RenderObject points_part(RenderObject ro, const GpuGeometry& g, size_t first, size_t count, float size) {
    ro.primitive = Primitive::Points;
    ro.attribs = {{0, g.positions, 3, false}, {2, g.colors, 4, true}};
    ro.first = uint32_t(first);
    ro.count = uint32_t(count);
    ro.shader.shading = "unlit";
    ro.shader.points = true;
    ro.shader.vertex_colors = true;
    ro.state.point_size = size;
    ro.state.depth_func = DepthFunc::LessEqual;
    ro.priority = 2;
    return ro;
}

}  // namespace

void BSplineNode::emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const {
    static const DrawMode control_net = parse_draw_mode("control_net"), control_points = parse_draw_mode("control_points"),
                          knots = parse_draw_mode("knots");
    GpuGeometry g = sink.geometry(object());
    if (g.n_vertices == 0) return;
    const bspline_draw::Counts n = bspline_draw::counts(object());
    const bool faces = g.n_triangle_indices != 0 && (has(modes, DrawMode::Flat) || has(modes, DrawMode::Smooth));
    if (faces) sink.add(faces_object(g, st, has(modes, DrawMode::Flat)));
    const uint32_t net = uint32_t(n.net_line_indices);
    if (has(modes, DrawMode::Wireframe) && g.n_edge_indices > net)
        sink.add(lines_part(render_object("lines", st), g, net, g.n_edge_indices - net,
                            faces ? st.material.line_color : st.material.base_color));
    if (has(modes, control_net) && net != 0)
        sink.add(lines_part(render_object("control_net", st), g, 0, net, Vec4f{0.1f, 0.2f, 0.8f, 1.0f}));
    if (has(modes, control_points) && n.control != 0) sink.add(points_part(render_object("control_points", st), g, 0, n.control, 7.0f));
    if (has(modes, knots) && n.markers != 0) sink.add(points_part(render_object("knots", st), g, n.control, n.markers, 7.0f));
    if (n.picked != 0) sink.add(points_part(render_object("picked", st), g, n.control + n.markers, n.picked, 9.0f));
}

}  // namespace of

#include "skeleton_node.h"

#include "skeleton_gpu.h"

namespace of {

DrawMode bone_lines_mode() {
    static const DrawMode m = register_draw_mode("bone_lines");
    return m;
}
DrawMode bone_octahedra_mode() {
    static const DrawMode m = register_draw_mode("bone_octahedra");
    return m;
}
DrawMode joint_spheres_mode() {
    static const DrawMode m = register_draw_mode("joint_spheres");
    return m;
}

void SkeletonNode::emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const {
    GpuGeometry g = sink.geometry(object());
    if (g.n_vertices == 0) return;
    const SkeletonGpuLayout layout = SkeletonGpuLayout::of(static_cast<const SkeletonObject&>(object()));
    auto solid = [&](const char* part, uint32_t first, uint32_t count) {
        if (count == 0) return;
        RenderObject ro = render_object(part, st);
        ro.primitive = Primitive::Triangles;
        ro.attribs = {{0, g.positions, 3, false}, {1, g.normals, 3, false}, {2, g.colors, 4, true}};
        ro.index_buffer = g.triangles;
        ro.first = first;
        ro.count = count;
        ro.shader.shading = "blinn_phong";
        ro.shader.vertex_colors = true;
        sink.add(std::move(ro));
    };
    if (has(modes, bone_octahedra_mode())) solid("bones", layout.octahedra_first, layout.octahedra_count);
    if (has(modes, joint_spheres_mode())) solid("joints", layout.spheres_first, layout.spheres_count);
    if (has(modes, bone_lines_mode()) && g.n_edge_indices != 0) {
        RenderObject ro = edges_object(g, st);
        ro.attribs.push_back({2, g.colors, 4, true});
        ro.shader.vertex_colors = true;
        sink.add(std::move(ro));
    }
}

}  // namespace of

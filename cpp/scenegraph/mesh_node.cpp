#include "openflipper/scenegraph/mesh_node.h"

#include "openflipper/scenegraph/fill_pass.h"

namespace of {

void MeshNode::emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const {
    GpuGeometry g = sink.geometry(object());
    if (g.n_vertices == 0) return;
    const bool has_faces = g.n_triangle_indices != 0;
    if (!has_faces || has(modes, DrawMode::Points)) {
        RenderObject ro = points_object(g, st, has(modes, DrawMode::VertexColors));
        if (has_faces) ro.material.base_color = st.material.line_color;
        sink.add(std::move(ro));
        if (!has_faces) return;
    }
    bool lines = has(modes, DrawMode::Wireframe) || has(modes, DrawMode::HiddenLine);
    bool fill = has(modes, DrawMode::Flat) || has(modes, DrawMode::Smooth) || has(modes, DrawMode::VertexColors) ||
                has(modes, DrawMode::FaceColors) || has(modes, DrawMode::Textured);
    if (fill || has(modes, DrawMode::HiddenLine)) {
        RenderObject ro = render_object("faces", st);
        ro.primitive = Primitive::Triangles;
        ro.attribs = {{0, g.positions, 3, false}, {1, g.normals, 3, false}};
        ro.index_buffer = g.triangles;
        ro.count = g.n_triangle_indices;
        bool flat = has(modes, DrawMode::Flat) || has(modes, DrawMode::FaceColors);
        ro.shader.shading = flat ? "flat" : "blinn_phong";
        if (has(modes, DrawMode::VertexColors) && g.has_vertex_colors) {
            ro.attribs.push_back({2, g.colors, 4, true});
            ro.shader.vertex_colors = true;
        }
        if (has(modes, DrawMode::Textured) && g.has_texcoords && st.texture) {
            ro.attribs.push_back({3, g.texcoords, 2, false});
            ro.textures = {sink.texture(*st.texture)};
            ro.shader.textured = true;
        }
        bool face_colors = has(modes, DrawMode::FaceColors) && g.has_face_colors;
        if (face_colors || g.has_selection) {
            ro.face_data = g.face_data;
            ro.face_selection = g.face_selection;
            ro.shader.face_data = true;
            ro.shader.face_colors = face_colors;
            ro.shader.selection = g.has_selection;
        }
        set_fill_pass_state(ro, fill, lines);
        sink.add(std::move(ro));
    }
    if (lines && g.n_edge_indices) {
        RenderObject ro = edges_object(g, st);
        ro.material.base_color = fill || has(modes, DrawMode::HiddenLine) ? st.material.line_color : st.material.base_color;
        sink.add(std::move(ro));
    }
}

}  // namespace of

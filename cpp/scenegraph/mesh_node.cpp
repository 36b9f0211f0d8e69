#include "openflipper/scenegraph/mesh_node.h"

#include <algorithm>
#include <shared_mutex>
#include <vector>

#include "openflipper/core/data_lock.h"
#include "openflipper/scenegraph/fill_pass.h"
#include "openflipper/types/mesh_object.h"

namespace of {

void MeshNode::warn_missing_data(const GpuGeometry& g, DrawMode modes, bool has_texture) const {
    auto note = [&](const char* mode, const char* what, const char* instead) {
        warn_once(std::string("missing ") + mode + " " + object().type_name() + " " + object().name(),
                  object().type_name() + " '" + object().name() + "' has no " + what + ": draw mode " + mode + " shows " + instead);
    };
    if (has(modes, DrawMode::VertexColors) && !g.has_vertex_colors) note("vertex_colors", "vertex colors", "its base color");
    if (has(modes, DrawMode::FaceColors) && !g.has_face_colors) note("face_colors", "face colors", "its base color");
    if (has(modes, DrawMode::Textured) && !(g.has_texcoords && has_texture))
        note("textured", g.has_texcoords ? "texture (set obj.texture)" : "texture coordinates", "its base color");
}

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
    // The selection mode alone draws the faces smooth, under the highlighted selection.
    bool selection_only = (uint32_t(modes) & ~uint32_t(DrawMode::SelectionOverlay)) == 0;
    bool fill = has(modes, DrawMode::Flat) || has(modes, DrawMode::Smooth) || has(modes, DrawMode::VertexColors) ||
                has(modes, DrawMode::FaceColors) || has(modes, DrawMode::Textured) || selection_only;
    if (fill) warn_missing_data(g, modes, st.texture != nullptr);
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
        set_fill_pass_state(ro, fill, lines || has_selected_elements(g));  // pushed back under selected edges and vertices too
        sink.add(std::move(ro));
    }
    if (lines && g.n_edge_indices) {
        RenderObject ro = edges_object(g, st);
        set_line_color(ro, st, fill || has(modes, DrawMode::HiddenLine));
        fade_lines(ro, median_edge_length());
        sink.add(std::move(ro));
    }
    emit_selected(sink, st, g);
}

namespace {
template <class Mesh>
double median_of_sampled_edges(const Mesh& mesh) {
    const size_t n = mesh.n_edges();
    if (n == 0) return 0.0;
    constexpr size_t kSamples = 1024;  // a median of this many is stable to a few percent, at no cost per frame
    const size_t step = std::max<size_t>(n / kSamples, 1);
    std::vector<double> lengths;
    for (size_t e = 0; e < n; e += step) lengths.push_back(double(mesh.calc_edge_length(typename Mesh::EdgeHandle(int(e)))));
    auto mid = lengths.begin() + std::ptrdiff_t(lengths.size() / 2);
    std::nth_element(lengths.begin(), mid, lengths.end());
    return *mid;
}
}  // namespace

void MeshNode::fade_lines(RenderObject& ro, double edge_length) {
    if (!(edge_length > 0)) return;
    ro.shader.modifiers.push_back("line_fade");
    ro.uniforms["u_line_fade"] = {float(edge_length), kLineFadeWidths * ro.state.line_width, 0, 0};
    ro.state.blend = true;
    ro.state.depth_write = false;
}

double MeshNode::median_edge_length() const {
    const auto object_lock = data_lock(object());
    std::shared_lock reading(*object_lock);  // a job may swap its result in meanwhile
    if (auto* tri = dynamic_cast<const TriangleMeshObject*>(&object())) return median_of_sampled_edges(tri->mesh());
    if (auto* poly = dynamic_cast<const PolyMeshObject*>(&object())) return median_of_sampled_edges(poly->mesh());
    return 0.0;
}

bool MeshNode::has_selected_elements(const GpuGeometry& g) {
    for (const char* name : {"selected_edges", "selected_vertices"}) {
        auto it = g.edge_ranges.find(name);
        if (it != g.edge_ranges.end() && it->second.count) return true;
    }
    return false;
}

void MeshNode::emit_selected(GeometrySink& sink, const TraversalState& st, const GpuGeometry& g) const {
    auto range = [&](const char* name) {
        auto it = g.edge_ranges.find(name);
        return it == g.edge_ranges.end() ? IndexRange{} : it->second;
    };
    IndexRange edges = range("selected_edges"), vertices = range("selected_vertices");
    if (edges.count) {
        RenderObject ro = edges_object(g, st);
        ro.debug_name = object().name() + ":selected_edges";
        ro.first = edges.first;
        ro.count = edges.count;
        ro.material.base_color = st.material.selection_color;
        ro.state.line_width = 3.0f;
        ro.priority = 2;
        sink.add(std::move(ro));
    }
    if (vertices.count) {
        RenderObject ro = render_object("selected_vertices", st, false);
        ro.primitive = Primitive::Points;
        ro.attribs = {{0, g.positions, 3, false}};
        ro.index_buffer = g.edges;
        ro.first = vertices.first;
        ro.count = vertices.count;
        ro.shader.shading = "unlit";
        ro.shader.points = true;
        ro.material.base_color = st.material.selection_color;
        ro.state.point_size = 8.0f;
        ro.state.depth_func = DepthFunc::LessEqual;
        ro.priority = 2;
        sink.add(std::move(ro));
    }
}

}  // namespace of

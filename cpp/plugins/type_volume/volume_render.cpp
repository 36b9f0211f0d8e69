#include "volume_render.h"

#include "openflipper/core/errors.h"
#include "openflipper/scenegraph/fill_pass.h"
#include "volume_draw.h"

namespace of::volume {

DrawMode cells_shrunk_mode() {
    static const DrawMode m = register_draw_mode("cells_shrunk");
    return m;
}

DrawMode cells_colored_mode() {
    static const DrawMode m = register_draw_mode("cells_colored");
    return m;
}

namespace {

const VolumeMeshObject& volume_of(const DataObject& o) {
    const auto* vm = as_volume_mesh(&o);
    if (!vm) throw InvalidInput("volume mesh geometry: not a volume mesh: a " + o.type_name());
    return *vm;
}

// The soup's vertex -> (mesh vertex, face, cell) maps, kept so colors are redone alone.
struct VolumeGpuState final : GpuBuilderState {
    DrawParts parts;
    size_t selected_edges = 0;  // pairs appended to the uploaded edge buffer
};

class VolumeGpu final : public GpuGeometryBuilder {
public:
    void update(const DataObject& obj, GpuBuild& b) const override {
        const VolumeMeshObject& vm = volume_of(obj);
        auto* state = dynamic_cast<VolumeGpuState*>(b.state.get());
        // A cut changes which cells are kept: it is announced as a color-like view change, so
        // the soup is rebuilt whenever anything but the selection is stale.
        const bool rebuild = !state || b.topology || b.geometry_changed || b.color;
        if (rebuild) {
            auto fresh = std::make_unique<VolumeGpuState>();
            fresh->parts = build_draw_parts(vm);
            const DrawParts& d = fresh->parts;
            GpuGeometry& g = b.geometry;
            b.upload(g.positions, d.positions);
            b.upload(g.normals, d.normals);
            b.upload(g.triangles, d.triangles);
            b.upload(g.edges, d.edges);
            g.n_vertices = uint32_t(d.vertex.size());
            g.n_triangle_indices = uint32_t(d.triangles.size());
            g.n_edge_indices = uint32_t(d.edges.size());
            g.triangle_ranges = {{"surface", d.surface_triangles}, {"shrunk", d.shrunk_triangles}};
            g.edge_ranges = {{"surface", d.surface_edges}, {"shrunk", d.shrunk_edges}, {"points", d.points}};
            b.triangle_primitive = d.triangle_face;
            b.state = std::move(fresh);
            state = static_cast<VolumeGpuState*>(b.state.get());
        }
        std::vector<uint32_t> colors = draw_colors(vm, state->parts);
        b.upload(b.geometry.colors, colors);
        b.geometry.has_vertex_colors = !colors.empty();
        // Selected edges: their pairs after the soup's edges, uploaded again when they change.
        const std::vector<uint32_t> selected = selected_edge_pairs(vm);
        if (rebuild || !selected.empty() || state->selected_edges != 0) {
            std::vector<uint32_t> edges = state->parts.edges;
            edges.insert(edges.end(), selected.begin(), selected.end());
            b.upload(b.geometry.edges, edges);
            b.geometry.n_edge_indices = uint32_t(edges.size());
            b.geometry.edge_ranges["selected_edges"] = {uint32_t(state->parts.edges.size()), uint32_t(selected.size())};
            state->selected_edges = selected.size() / 2;
        }
    }
};

class VolumeNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override {
        const GpuGeometry g = sink.geometry(object());
        if (g.n_vertices == 0) return;
        const bool shrunk = has(modes, cells_shrunk_mode());
        const bool colored = has(modes, cells_colored_mode());
        const bool fill = shrunk || colored || has(modes, DrawMode::Flat) || has(modes, DrawMode::Smooth);
        const bool lines = has(modes, DrawMode::Wireframe) || has(modes, DrawMode::HiddenLine);
        const char* part = shrunk ? "shrunk" : "surface";
        if (has(modes, DrawMode::Points)) {
            RenderObject ro = points_object(g, st, true);
            ro.count = range(g.edge_ranges, "points").count;
            if (fill) ro.material.base_color = st.material.line_color;
            sink.add(std::move(ro));
        }
        if (fill || has(modes, DrawMode::HiddenLine)) {
            const IndexRange r = range(g.triangle_ranges, part);
            RenderObject ro = render_object(std::string("faces.") + part, st);
            ro.primitive = Primitive::Triangles;
            ro.attribs = {{0, g.positions, 3, false}, {1, g.normals, 3, false}};
            ro.index_buffer = g.triangles;
            ro.first = r.first;
            ro.count = r.count;
            ro.shader.shading = has(modes, DrawMode::Smooth) && !shrunk && !colored ? "blinn_phong" : "flat";
            if (g.has_vertex_colors) {
                ro.attribs.push_back({2, g.colors, 4, true});
                ro.shader.vertex_colors = true;
            }
            set_fill_pass_state(ro, fill, lines || range(g.edge_ranges, "selected_edges").count);  // pushed back under selected edges too
            if (r.count) sink.add(std::move(ro));
        }
        if (lines) {
            const IndexRange r = range(g.edge_ranges, part);
            RenderObject ro = edges_object(g, st);
            ro.first = r.first;
            ro.count = r.count;
            ro.material.base_color = fill || has(modes, DrawMode::HiddenLine) ? st.material.line_color : st.material.base_color;
            if (r.count) sink.add(std::move(ro));
        }
        if (const IndexRange r = range(g.edge_ranges, "selected_edges"); r.count) {
            RenderObject ro = edges_object(g, st);
            ro.debug_name = object().name() + ":selected_edges";
            ro.first = r.first;
            ro.count = r.count;
            ro.material.base_color = st.material.selection_color;
            ro.state.line_width = 3.0f;
            ro.priority = 2;
            sink.add(std::move(ro));
        }
    }

private:
    static IndexRange range(const std::map<std::string, IndexRange>& ranges, const std::string& name) {
        auto it = ranges.find(name);
        return it == ranges.end() ? IndexRange{} : it->second;
    }
};

}  // namespace

std::shared_ptr<const GpuGeometryBuilder> volume_gpu() { return std::make_shared<VolumeGpu>(); }
std::shared_ptr<const NodeFactory> volume_node_factory() { return node_factory<VolumeNode>(); }

}  // namespace of::volume

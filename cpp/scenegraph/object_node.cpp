#include "openflipper/scenegraph/object_node.h"

#include <map>
#include <mutex>
#include <set>

#include "openflipper/core/logger.h"

namespace of {

namespace {

Mat4f to_float(const Mat4& m) {
    Mat4f r;
    for (int i = 0; i < 16; ++i) r[i] = float(m[i]);
    return r;
}

}  // namespace

void warn_once(const std::string& key, const std::string& message) {
    static std::mutex mutex;
    {
        std::lock_guard lock(mutex);
        static std::set<std::string> seen;  // guarded by mutex
        if (!seen.insert(key).second) return;
    }
    log().warning("scenegraph", message);
}

TypeDrawModes TypeDrawModes::parse(const std::vector<std::string>& names) {
    TypeDrawModes m;
    if (names.empty()) return m;
    m.supported = DrawMode::None;
    for (const std::string& name : names) {
        DrawMode mode = parse_draw_mode(name);
        m.supported = m.supported | mode;
        if (m.fallback == DrawMode::None) m.fallback = mode;
    }
    return m;
}

ObjectNode::ObjectNode(std::shared_ptr<const DataObject> obj, const TypeDrawModes& modes)
    : BaseNode(obj->name()), object_(std::move(obj)), modes_(modes) {}

DrawMode ObjectNode::drawn_modes(DrawMode requested) const {
    DrawMode drawn = DrawMode(uint32_t(requested) & uint32_t(modes_.supported));
    if (drawn == DrawMode::None) drawn = modes_.fallback;
    DrawMode missing = DrawMode(uint32_t(requested) & ~uint32_t(modes_.supported));
    if (missing != DrawMode::None) warn_missing(missing, drawn);
    return drawn;
}

void ObjectNode::warn_missing(DrawMode missing, DrawMode drawn) const {
    static std::mutex mutex;
    const std::string& type = object_->type_name();
    uint32_t fresh;
    {
        std::lock_guard lock(mutex);
        static std::map<std::string, uint32_t> warned;  // type -> modes warned about; guarded by mutex
        uint32_t& w = warned[type];
        fresh = uint32_t(missing) & ~w;
        w |= uint32_t(missing);
    }
    if (!fresh) return;
    std::string listed = draw_mode_to_string(modes_.supported);
    for (size_t p = listed.find('+'); p != std::string::npos; p = listed.find('+', p)) listed.replace(p, 1, ", ");
    for (uint32_t bit = 1; bit; bit <<= 1)
        if (fresh & bit)
            log().warning("scenegraph", type + " has no draw mode '" + draw_mode_to_string(DrawMode(bit)) + "' (has: " + listed +
                                            "); its objects draw " + draw_mode_to_string(drawn) + " instead");
}

void ObjectNode::emit(GeometrySink& sink, const TraversalState& st, DrawMode modes) const {
    DrawMode drawn = drawn_modes(modes);
    if (drawn != DrawMode::None) emit_object(sink, st, drawn);
}

RenderObject ObjectNode::render_object(const std::string& part, const TraversalState& st, bool with_id) const {
    RenderObject ro;
    ro.debug_name = object_->name() + ":" + part;
    if (with_id) ro.object_id = object_->id();
    ro.source = object_.get();
    ro.model = to_float(st.model);
    ro.material = st.material;
    ro.state = st.state;
    if (st.material.opacity < 1.0f) {  // blended after the opaque objects; renderers that peel composite it per pixel
        ro.translucent = true;
        ro.state.blend = true;
        ro.state.depth_write = false;
    }
    return ro;
}

RenderObject ObjectNode::points_object(const GpuGeometry& g, const TraversalState& st, bool colors) const {
    RenderObject ro = render_object("points", st);
    ro.primitive = Primitive::Points;
    ro.attribs = {{0, g.positions, 3, false}};
    ro.count = g.n_vertices;
    ro.shader.shading = "unlit";
    ro.shader.points = true;
    if (colors && g.has_vertex_colors) {
        ro.attribs.push_back({2, g.colors, 4, true});
        ro.shader.vertex_colors = true;
    }
    return ro;
}

RenderObject ObjectNode::faces_object(const GpuGeometry& g, const TraversalState& st, bool flat) const {
    RenderObject ro = render_object("faces", st);
    ro.primitive = Primitive::Triangles;
    ro.attribs = {{0, g.positions, 3, false}, {1, g.normals, 3, false}};
    ro.index_buffer = g.triangles;
    ro.count = g.n_triangle_indices;
    ro.shader.shading = flat ? "flat" : "blinn_phong";
    return ro;
}

RenderObject ObjectNode::edges_object(const GpuGeometry& g, const TraversalState& st) const {
    RenderObject ro = render_object("edges", st, false);
    ro.primitive = Primitive::Lines;
    ro.attribs = {{0, g.positions, 3, false}};
    ro.index_buffer = g.edges;
    ro.count = g.n_edge_indices;
    ro.shader.shading = "unlit";
    ro.state.depth_func = DepthFunc::LessEqual;
    ro.state.line_width = st.material.line_width;
    ro.priority = 1;
    return ro;
}

void ObjectNode::set_line_color(RenderObject& ro, const TraversalState& st, bool over_faces) {
    ro.material.base_color = over_faces || st.material.line_color_set ? st.material.line_color : st.material.base_color;
    if (ro.material.base_color[3] < 1.0f && !ro.translucent) {
        ro.translucent = true;
        ro.state.blend = true;
        ro.state.depth_write = false;
    }
}

}  // namespace of

#include "openflipper/scenegraph/object_node.h"

#include <mutex>
#include <set>

#include "openflipper/core/logger.h"

namespace of {

namespace {

constexpr DrawMode kEveryMode = DrawMode(~0u);

Mat4f to_float(const Mat4& m) {
    Mat4f r;
    for (int i = 0; i < 16; ++i) r[i] = float(m[i]);
    return r;
}

}  // namespace

void warn_once(const std::string& key, const std::string& message) {
    static std::mutex mutex;
    static std::set<std::string> seen;
    {
        std::lock_guard lock(mutex);
        if (!seen.insert(key).second) return;
    }
    log().warning("scenegraph", message);
}

ObjectNode::ObjectNode(std::shared_ptr<const DataObject> obj, const std::vector<std::string>& draw_modes)
    : BaseNode(obj->name()), object_(std::move(obj)), supported_(draw_modes.empty() ? kEveryMode : DrawMode::None) {
    for (const std::string& m : draw_modes) {
        DrawMode mode = parse_draw_mode(m);
        supported_ = supported_ | mode;
        if (fallback_ == DrawMode::None) fallback_ = mode;
    }
}

DrawMode ObjectNode::drawn_modes(DrawMode requested) const {
    DrawMode drawn = DrawMode(uint32_t(requested) & uint32_t(supported_));
    DrawMode missing = DrawMode(uint32_t(requested) & ~uint32_t(supported_));
    if (missing != DrawMode::None) {
        const std::string& type = object_->type_name();
        std::string listed;
        for (const std::string& name : draw_mode_names())
            if (has(supported_, parse_draw_mode(name))) listed += (listed.empty() ? "" : ", ") + name;
        for (const std::string& name : draw_mode_names()) {
            if (!has(missing, parse_draw_mode(name))) continue;
            warn_once("draw mode " + type + " " + name,
                      type + " has no draw mode '" + name + "' (has: " + listed + "); its objects draw " +
                          draw_mode_to_string(drawn == DrawMode::None ? fallback_ : drawn) + " instead");
        }
    }
    return drawn == DrawMode::None ? fallback_ : drawn;
}

void ObjectNode::emit(GeometrySink& sink, const TraversalState& st, DrawMode modes) const {
    DrawMode drawn = drawn_modes(modes);
    if (drawn != DrawMode::None) emit_object(sink, st, drawn);
}

RenderObject ObjectNode::render_object(const std::string& part, const TraversalState& st, bool with_id) const {
    RenderObject ro;
    ro.debug_name = object_->name() + ":" + part;
    if (with_id) ro.object_id = object_->id();
    ro.model = to_float(st.model);
    ro.material = st.material;
    ro.state = st.state;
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

RenderObject ObjectNode::edges_object(const GpuGeometry& g, const TraversalState& st) const {
    RenderObject ro = render_object("edges", st, false);
    ro.primitive = Primitive::Lines;
    ro.attribs = {{0, g.positions, 3, false}};
    ro.index_buffer = g.edges;
    ro.count = g.n_edge_indices;
    ro.shader.shading = "unlit";
    ro.state.depth_func = DepthFunc::LessEqual;
    ro.priority = 1;
    return ro;
}

}  // namespace of

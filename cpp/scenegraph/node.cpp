#include "openflipper/scenegraph/node.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "openflipper/core/scene.h"
#include "openflipper/core/type_registry.h"
#include "openflipper/scenegraph/node_factory.h"

namespace of {

std::string ShaderDesc::key() const {
    std::string k = shading;
    k += vertex_colors ? "|vc" : "|-";
    k += face_data ? "|fd" : "|-";
    k += face_colors ? "|fc" : "|-";
    k += selection ? "|sel" : "|-";
    k += points ? "|pt" : "|-";
    k += textured ? "|tex" : "|-";
    k += "|l" + std::to_string(lights);
    for (auto& m : modifiers) k += "|m:" + m;
    return k;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    return r;
}

BoundingBox transform_box(const BoundingBox& b, const Mat4& m) {
    BoundingBox r;
    if (!b.valid) return r;
    for (int i = 0; i < 8; ++i) {
        double p[3] = {(i & 1) ? b.max[0] : b.min[0], (i & 2) ? b.max[1] : b.min[1], (i & 4) ? b.max[2] : b.min[2]};
        double q[3];
        for (int k = 0; k < 3; ++k) q[k] = m[k] * p[0] + m[4 + k] * p[1] + m[8 + k] * p[2] + m[12 + k];
        r.extend(q);
    }
    return r;
}

BoundingBox BaseNode::bounding_box() const {
    BoundingBox b = own_bounding_box();
    for (auto& c : children_)
        if (c->visible()) b.extend(c->bounding_box());
    return transform_box(b, local_transform());
}

void TransformNode::enter(TraversalState& st) const { st.model = multiply(st.model, matrix_); }

void StateNode::enter(TraversalState& st) const {
    if (changes_.point_size) st.state.point_size = *changes_.point_size;
    if (changes_.depth_test) st.state.depth_test = *changes_.depth_test;
    if (changes_.cull_back) st.state.cull_back = *changes_.cull_back;
}

namespace {

Mat4f to_float(const Mat4& m) {
    Mat4f r;
    for (int i = 0; i < 16; ++i) r[i] = float(m[i]);
    return r;
}

RenderObject base_object(const std::string& name, const TraversalState& st) {
    RenderObject ro;
    ro.debug_name = name;
    ro.model = to_float(st.model);
    ro.material = st.material;
    ro.state = st.state;
    return ro;
}

}  // namespace

LinesNode::LinesNode(std::vector<float> xyz, Vec4f color, std::string name)
    : BaseNode(std::move(name)), xyz_(std::move(xyz)), color_(color) {}

BoundingBox LinesNode::own_bounding_box() const {
    BoundingBox b;
    for (size_t i = 0; i + 2 < xyz_.size(); i += 3) {
        double p[3] = {xyz_[i], xyz_[i + 1], xyz_[i + 2]};
        b.extend(p);
    }
    return b;
}

void LinesNode::emit(GeometrySink& sink, const TraversalState& st, DrawMode) const {
    if (xyz_.size() < 6) return;
    GpuGeometry g = sink.lines(cache_key_ ? cache_key_ : this, xyz_, version_);
    RenderObject ro = base_object(name(), st);
    ro.primitive = Primitive::Lines;
    ro.attribs = {{0, g.positions, 3, false}};
    ro.count = g.n_vertices;
    ro.shader.shading = "unlit";
    ro.material.base_color = color_;
    ro.layer = Layer::Overlay;
    sink.add(std::move(ro));
}

namespace {
std::vector<float> box_lines(const BoundingBox& b) {
    std::vector<float> v;
    if (!b.valid) return v;
    auto corner = [&](int i) {
        v.push_back(float((i & 1) ? b.max[0] : b.min[0]));
        v.push_back(float((i & 2) ? b.max[1] : b.min[1]));
        v.push_back(float((i & 4) ? b.max[2] : b.min[2]));
    };
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit)) {
                corner(i);
                corner(i | bit);
            }
    return v;
}
}  // namespace

BoundingBoxNode::BoundingBoxNode(const BoundingBox& b, Vec4f color) : LinesNode(box_lines(b), color, "bounding_box") {}

CoordsysNode::CoordsysNode(double size) : BaseNode("coordsys") {
    float s = float(size);
    add_child<LinesNode>(std::vector<float>{0, 0, 0, s, 0, 0}, Vec4f{1, 0, 0, 1}, "x_axis");
    add_child<LinesNode>(std::vector<float>{0, 0, 0, 0, s, 0}, Vec4f{0, 1, 0, 1}, "y_axis");
    add_child<LinesNode>(std::vector<float>{0, 0, 0, 0, 0, s}, Vec4f{0, 0, 1, 1}, "z_axis");
}

namespace {
std::vector<float> frustum_lines(const Camera& cam) {
    Vec3 c[8];
    for (int i = 0; i < 8; ++i)
        c[i] = cam.unproject({(i & 1) ? double(cam.width()) : 0.0, (i & 2) ? double(cam.height()) : 0.0, (i & 4) ? 1.0 : 0.0});
    std::vector<float> v;
    auto seg = [&](int a, int b) {
        for (int k = 0; k < 3; ++k) v.push_back(float(c[a][k]));
        for (int k = 0; k < 3; ++k) v.push_back(float(c[b][k]));
    };
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit)) seg(i, i | bit);
    return v;
}
}  // namespace

FrustumNode::FrustumNode(const Camera& cam, Vec4f color, std::string name) : LinesNode(frustum_lines(cam), color, std::move(name)) {}

namespace {

// A type's node factory and parsed draw modes, looked up once per graph (null factory: not drawn).
struct NodeMaker {
    std::shared_ptr<const NodeFactory> factory;
    TypeDrawModes modes;
};

NodeMaker node_maker(const std::string& type) {
    if (!TypeRegistry::instance().has(type)) {
        warn_once("node " + type, "objects of type " + type + " are not drawn: the type is not registered");
        return {};
    }
    TypeHooks hooks = TypeRegistry::instance().get(type).hooks;
    if (!hooks.node) {  // not drawn, so its draw modes (which may name modes of its own) are not parsed either
        warn_once("node " + type, "objects of type " + type + " are not drawn: the type has no scene-graph node (TypeHooks::node)");
        return {};
    }
    return {hooks.node, TypeDrawModes::parse(hooks.draw_modes)};
}

// Builds the subtrees of a group's children (kNoObject: the scene's top level) under parent.
class GraphBuilder {
public:
    explicit GraphBuilder(const Scene& scene) {
        for (ObjectId id : scene.ids()) {
            auto obj = scene.shared(id);
            ObjectId group = obj->parent();
            children_[group != kNoObject && scene.contains(group) ? group : kNoObject].push_back(std::move(obj));
        }
    }

    void add_children(BaseNode& parent, ObjectId group) {
        auto it = children_.find(group);
        if (it == children_.end()) return;
        for (const auto& obj : it->second)
            if (obj->visible()) add_object(parent, obj);
    }

private:
    void add_object(BaseNode& parent, const std::shared_ptr<DataObject>& obj) {
        const bool group = obj->type_name() == "Group";
        const NodeMaker* make = group ? nullptr : &maker(obj->type_name());
        if (make && !make->factory) return;
        auto& t = parent.add_child<TransformNode>(obj->transform(), obj->name() + ":transform");
        const Appearance& look = obj->appearance();
        BaseNode* below = &t;
        StateChanges changes{look.point_size, look.depth_test, look.backface_culling};
        if (!changes.empty()) below = &below->add_child<StateNode>(changes, obj->name() + ":state");
        BaseNode* content = below;
        if (group) {
            add_children(*below, obj->id());
        } else {
            content = &below->add_child<MaterialNode>(material_of(look), obj->name() + ":material");
            BaseNode* textured = content;
            if (look.texture) textured = &content->add_child<TextureNode>(look.texture, obj->name() + ":texture");
            textured->adopt_child(make->factory->make_node(std::shared_ptr<const DataObject>(obj), make->modes));
        }
        BoundingBox box;  // of the content, in the object's coordinates
        for (auto& c : content->children()) box.extend(c->bounding_box());
        if (look.show_bounding_box && box.valid) below->add_child<BoundingBoxNode>(box);
        if (look.show_coordsys) below->add_child<CoordsysNode>(axes_length(box));
    }

    static Material material_of(const Appearance& look) {
        Material material;
        if (look.base_color) material.base_color = *look.base_color;
        material.opacity = look.opacity;
        if (look.line_color) {
            material.line_color = *look.line_color;
            material.line_color_set = true;
        }
        material.line_width = look.line_width;
        return material;
    }

    static double axes_length(const BoundingBox& b) {
        if (!b.valid) return 1.0;
        double side = std::max({b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]});
        return side > 0 ? 0.5 * side : 1.0;
    }

    const NodeMaker& maker(const std::string& type) {
        auto it = makers_.find(type);
        if (it == makers_.end()) it = makers_.emplace(type, node_maker(type)).first;
        return it->second;
    }

    std::map<ObjectId, std::vector<std::shared_ptr<DataObject>>> children_;  // by group, in id order
    std::map<std::string, NodeMaker> makers_;
};

}  // namespace

std::unique_ptr<BaseNode> build_scene_graph(const Scene& scene) {
    auto root = std::make_unique<BaseNode>("root");
    GraphBuilder(scene).add_children(*root, kNoObject);
    return root;
}

}  // namespace of

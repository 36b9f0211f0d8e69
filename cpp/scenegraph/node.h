#pragma once
// Scene graph nodes. A node's state (transform, material, render state)
// applies to its subtree; bounding boxes propagate up with transforms.
// Two ways to draw: the classical draw(sink, modes) of every node, and the
// advanced emit(sink, state, modes) producing RenderObjects for sorting.
// Both go through a GeometrySink the renderer implements (GPU buffers).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/scenegraph/camera.h"
#include "openflipper/scenegraph/draw_mode.h"
#include "openflipper/scenegraph/render_object.h"

namespace of {

// GPU geometry of one object, built and cached by the renderer.
// A range [first, first + count) of an index buffer.
struct IndexRange {
    uint32_t first = 0, count = 0;
};

struct GpuGeometry {
    BufferHandle positions, normals, colors;  // float3, float3, ubyte4
    BufferHandle texcoords;                   // float2 per vertex (when the mesh has them)
    BufferHandle triangles, edges;            // uint32 index buffers
    BufferHandle face_data;                   // per triangle uint32 RGBA8 face color
    BufferHandle face_selection;              // per triangle selection byte (4 per uint32)
    uint32_t n_vertices = 0, n_triangle_indices = 0, n_edge_indices = 0;
    bool has_vertex_colors = false, has_face_colors = false, has_selection = false, has_texcoords = false;
    // Named parts of the index buffers that a type's builder lays out and its node draws ("surface", "shrunk").
    std::map<std::string, IndexRange> triangle_ranges, edge_ranges;
};

// What nodes emit into; the renderer implements it.
class GeometrySink {
public:
    virtual ~GeometrySink() = default;
    virtual GpuGeometry geometry(const DataObject& obj) = 0;                   // cached, updated by versions
    virtual GpuGeometry lines(const void* key, const std::vector<float>& xyz, uint64_t version) = 0;  // pairs of points
    virtual TextureHandle texture(const TextureImage& image) = 0;  // cached by image serial
    virtual void add(RenderObject ro) = 0;
};

struct TraversalState {
    Mat4 model{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    Material material;
    RenderState state;
    const TextureImage* texture = nullptr;  // set by a TextureNode for its subtree
};

class BaseNode {
public:
    explicit BaseNode(std::string name = "node") : name_(std::move(name)) {}
    virtual ~BaseNode() = default;
    BaseNode(const BaseNode&) = delete;
    BaseNode& operator=(const BaseNode&) = delete;

    template <class T, class... Args>
    T& add_child(Args&&... args) {
        auto n = std::make_unique<T>(std::forward<Args>(args)...);
        T& r = *n;
        r.parent_ = this;
        children_.push_back(std::move(n));
        return r;
    }
    // Takes a node made elsewhere (a type's NodeFactory) as the last child.
    BaseNode& adopt_child(std::unique_ptr<BaseNode> n) {
        n->parent_ = this;
        children_.push_back(std::move(n));
        return *children_.back();
    }
    const std::vector<std::unique_ptr<BaseNode>>& children() const { return children_; }
    BaseNode* parent() const { return parent_; }
    const std::string& name() const { return name_; }
    bool visible() const { return visible_; }
    void set_visible(bool v) { visible_ = v; }

    // Bounds of this node and its subtree in the parent's coordinates.
    BoundingBox bounding_box() const;
    virtual BoundingBox own_bounding_box() const { return {}; }

    // Changes the traversal state for the subtree (transform, material, state).
    virtual void enter(TraversalState&) const {}
    // Classical interface: draws itself right away for the given modes.
    virtual void draw(GeometrySink& sink, const TraversalState& st, DrawMode modes) const { emit(sink, st, modes); }
    // Advanced interface: emits render objects.
    virtual void emit(GeometrySink&, const TraversalState&, DrawMode) const {}

    // Visits the visible subtree depth first, calling fn(node, state).
    template <class F>
    void traverse(const TraversalState& parent_state, F&& fn) const {
        if (!visible_) return;
        TraversalState st = parent_state;
        enter(st);
        fn(*this, st);
        for (auto& c : children_) c->traverse(st, fn);
    }

protected:
    virtual Mat4 local_transform() const { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

private:
    std::string name_;
    bool visible_ = true;
    BaseNode* parent_ = nullptr;
    std::vector<std::unique_ptr<BaseNode>> children_;
};

class TransformNode : public BaseNode {
public:
    explicit TransformNode(const Mat4& m, std::string name = "transform") : BaseNode(std::move(name)), matrix_(m) {}
    void enter(TraversalState& st) const override;
    const Mat4& matrix() const { return matrix_; }
    void set_matrix(const Mat4& m) { matrix_ = m; }

protected:
    Mat4 local_transform() const override { return matrix_; }

private:
    Mat4 matrix_;
};

class MaterialNode : public BaseNode {
public:
    explicit MaterialNode(const Material& m, std::string name = "material") : BaseNode(std::move(name)), material_(m) {}
    void enter(TraversalState& st) const override { st.material = material_; }
    Material& material() { return material_; }

private:
    Material material_;
};

// The parts of the render state a StateNode sets for its subtree; the others stay as inherited.
struct StateChanges {
    std::optional<float> point_size;
    std::optional<bool> depth_test;
    std::optional<bool> cull_back;
    bool empty() const { return !point_size && !depth_test && !cull_back; }
};

class StateNode : public BaseNode {  // render state for its subtree: point size, depth test, back-face culling
public:
    explicit StateNode(const StateChanges& s, std::string name = "state") : BaseNode(std::move(name)), changes_(s) {}
    void enter(TraversalState& st) const override;
    const StateChanges& changes() const { return changes_; }

private:
    StateChanges changes_;
};

class TextureNode : public BaseNode {  // its image textures the subtree in the "textured" draw mode
public:
    explicit TextureNode(std::shared_ptr<const TextureImage> image, std::string name = "texture")
        : BaseNode(std::move(name)), image_(std::move(image)) {}
    void enter(TraversalState& st) const override { st.texture = image_.get(); }
    const TextureImage& image() const { return *image_; }

private:
    std::shared_ptr<const TextureImage> image_;
};

class LinesNode : public BaseNode {
public:
    LinesNode(std::vector<float> xyz_pairs, Vec4f color, std::string name = "lines");
    BoundingBox own_bounding_box() const override;
    void emit(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override;
    void set_lines(std::vector<float> xyz_pairs) { xyz_ = std::move(xyz_pairs); ++version_; }
    // Lines rebuilt every frame from data that outlives them (a view's overlays) keep
    // their GPU buffer under the data's key and version instead of the node's address.
    void set_cache_key(const void* key, uint64_t version) { cache_key_ = key, version_ = version; }

protected:
    std::vector<float> xyz_;
    Vec4f color_;
    uint64_t version_ = 1;
    const void* cache_key_ = nullptr;
};

class BoundingBoxNode : public LinesNode {  // the 12 edges of a box
public:
    explicit BoundingBoxNode(const BoundingBox& b, Vec4f color = {1, 1, 0, 1});
};

class CoordsysNode : public BaseNode {  // x, y, z axes in red, green, blue
public:
    explicit CoordsysNode(double size = 1.0);
};

class FrustumNode : public LinesNode {  // a camera's view volume (remote views): its 12 edges
public:
    explicit FrustumNode(const Camera& cam, Vec4f color = {0, 1, 1, 1}, std::string name = "frustum");
};

// A graph mirroring a Scene and its groups: per visible object a transform
// node (its transform) under its group's, a state node when it sets render
// state, and for a Group its children's subtrees, else a material node and
// the node its type's NodeFactory makes (TypeHooks::node); its bounding-box
// and coordinate-system nodes when shown. A hidden group hides its subtree.
// Objects of a type without a node factory are left out, with one warning
// naming the type.
class Scene;
std::unique_ptr<BaseNode> build_scene_graph(const Scene& scene);

Mat4 multiply(const Mat4& a, const Mat4& b);
BoundingBox transform_box(const BoundingBox& b, const Mat4& m);

}  // namespace of

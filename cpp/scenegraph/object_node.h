#pragma once
// ObjectNode: the scene-graph node of one data object, made by its type's
// NodeFactory (TypeHooks::node, see node_factory.h). It draws the draw
// modes its type supports (TypeHooks::draw_modes): modes a view asks for
// that the type lacks are left out, with one warning per type and mode,
// and when none is left it draws the type's first mode. Subclasses emit the
// render objects of the modes left (emit_object) from the object's GPU
// geometry, which the type's GpuGeometryBuilder made.
#include <memory>
#include <string>
#include <vector>

#include "openflipper/scenegraph/node.h"

namespace of {

// The draw modes of a type, parsed once from its TypeHooks::draw_modes.
struct TypeDrawModes {
    DrawMode supported = DrawMode(~0u);  // every mode when the type lists none
    DrawMode fallback = DrawMode::None;  // drawn when a view asks for none of the supported ones
    // names: single-mode names ("points", "wireframe"...), the first is the
    // fallback. Throws InvalidInput for an unknown name.
    static TypeDrawModes parse(const std::vector<std::string>& names);
};

class ObjectNode : public BaseNode {
public:
    ObjectNode(std::shared_ptr<const DataObject> obj, const TypeDrawModes& modes);

    BoundingBox own_bounding_box() const override { return object_->bounding_box(); }
    void emit(GeometrySink& sink, const TraversalState& st, DrawMode modes) const final;
    const DataObject& object() const { return *object_; }
    // The modes drawn for a view's modes; warns once per type and mode left out.
    DrawMode drawn_modes(DrawMode requested) const;

protected:
    virtual void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const = 0;
    // A render object named "<object name>:<part>" with the traversal's
    // transform, material and state; with_id: it carries the object's id (picking).
    // Below full opacity it is translucent: blended, no depth writes.
    RenderObject render_object(const std::string& part, const TraversalState& st, bool with_id = true) const;
    // g's vertices as round unlit points ("<name>:points"), in their colors when `colors` and g has them.
    RenderObject points_object(const GpuGeometry& g, const TraversalState& st, bool colors) const;
    // g's triangles lit ("<name>:faces"): flat shading, or Blinn-Phong with the vertex normals.
    RenderObject faces_object(const GpuGeometry& g, const TraversalState& st, bool flat) const;
    // g's edge index buffer as unlit lines ("<name>:edges", no object id), over the faces (drawn after them, depth <=).
    RenderObject edges_object(const GpuGeometry& g, const TraversalState& st) const;
    // The lines' color: the object's line color when it set one or the lines lie over its faces, else its
    // base color; a color with alpha below 1 makes them translucent (blended, no depth writes).
    static void set_line_color(RenderObject& edges, const TraversalState& st, bool over_faces);

private:
    void warn_missing(DrawMode missing, DrawMode drawn) const;  // once per type and mode

    std::shared_ptr<const DataObject> object_;
    TypeDrawModes modes_;
};

// Logs a warning the first time a key is seen in this process (per-type notes such as a missing draw mode).
void warn_once(const std::string& key, const std::string& message);

}  // namespace of

#pragma once
// MeshNode: the scene-graph node of TriangleMesh and PolyMesh objects.
// Faces in the fill modes (flat, smooth, vertex and face colors, textured;
// selected faces highlighted), edges in wireframe and hidden line (over
// depth-offset faces), vertices in the points mode or when the mesh has no
// faces. Draws from the GPU geometry of the mesh's builder (render/mesh_gpu.h).
#include "openflipper/scenegraph/object_node.h"

namespace of {

class MeshNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override;
};

}  // namespace of

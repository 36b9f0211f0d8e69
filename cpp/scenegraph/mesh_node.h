#pragma once
// MeshNode: the scene-graph node of TriangleMesh and PolyMesh objects.
// Faces in the fill modes (flat, smooth, vertex and face colors, textured;
// selected faces highlighted), edges in wireframe and hidden line (over
// depth-offset faces), vertices in the points mode or when the mesh has no
// faces. Draws from the GPU geometry of the mesh's builder (render/mesh_gpu.h).
// vertex_colors, face_colors and textured without the data show the base
// color, with one warning per object and mode. Selected faces are
// highlighted, selected edges and vertices drawn over the surface in the
// selection color, in every mode; the selection mode alone draws the faces
// smooth under them.
#include "openflipper/scenegraph/object_node.h"

namespace of {

class MeshNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override;

private:
    // Selected edges (wide lines) and vertices (large points) in the selection color, in every draw mode.
    void emit_selected(GeometrySink& sink, const TraversalState& st, const GpuGeometry& g) const;
    static bool has_selected_elements(const GpuGeometry& g);
    // The median length of up to 1024 evenly spaced edges, object units (0 without edges): what fade_lines scales by.
    double median_edge_length() const;
    // Fades lines (the "line_fade" shader modifier) whose edges, typically `edge_length` long in object
    // units, are shorter on screen than kLineFadeWidths line widths: their alpha is scaled by that length,
    // projected at each vertex's depth, over kLineFadeWidths * line width, so a dense mesh's lines darken
    // what they cover by a bounded amount instead of making a solid silhouette. Blended, no depth writes.
    static void fade_lines(RenderObject& edges, double edge_length);
    static constexpr float kLineFadeWidths = 8.0f;
    // One warning per object and mode asked for whose data (colors, texture) the mesh lacks.
    void warn_missing_data(const GpuGeometry& g, DrawMode modes, bool has_texture) const;
};

}  // namespace of

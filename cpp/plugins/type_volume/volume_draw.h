#pragma once
// What a volume mesh draws, as one vertex soup with three parts:
//   points   the mesh's vertices, in order (the points mode)
//   surface  the faces between a kept cell and a removed or missing one:
//            the boundary, and where a cut plane removes cells the faces
//            of the cut cells it opens (fan triangles, oriented out of
//            their kept cell, smooth normals shared at the mesh vertices)
//   shrunk   every kept cell's faces with the cell scaled by `shrink`
//            about its centroid (flat normals)
// Each drawn vertex remembers its mesh vertex, face and cell, so colors
// (cell colors, selections) are redone without the geometry.
#include <cstdint>
#include <vector>

#include "openflipper/scenegraph/node.h"
#include "openflipper/types/volume/volume_mesh.h"

namespace of::volume {

constexpr double kCellShrink = 0.75;

struct DrawParts {
    std::vector<float> positions, normals;             // 3 per drawn vertex
    std::vector<int32_t> vertex, face, cell;           // per drawn vertex: its mesh vertex, face and cell (-1: none)
    std::vector<uint32_t> triangles, edges;            // surface part first, then shrunk
    std::vector<uint32_t> triangle_face;               // per drawn triangle
    IndexRange points, surface_triangles, shrunk_triangles, surface_edges, shrunk_edges;
};

// with_shrunk: false leaves the shrunk part out (picking needs the surface only).
DrawParts build_draw_parts(const VolumeMeshObject& vm, double shrink = kCellShrink, bool with_shrunk = true);

// RGBA8 per drawn vertex: its cell's color (the mesh's cell colors) or
// the default material color, and the selection color where its vertex,
// face or cell is selected. Empty when nothing is colored or selected.
std::vector<uint32_t> draw_colors(const VolumeMeshObject& vm, const DrawParts& parts);

// The selected edges as pairs of drawn vertices of the points part (which
// are the mesh's vertices in order), drawn as wide lines in the selection
// color over every mode, as a surface mesh's selected edges are.
std::vector<uint32_t> selected_edge_pairs(const VolumeMeshObject& vm);

}  // namespace of::volume

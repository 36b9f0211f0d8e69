#pragma once
// Topology and geometry statistics of a face list: the numbers behind
// `m.info()` in Python and `openflipper info` on the command line.
#include <array>
#include <cstdint>
#include <optional>

#include "openflipper/types/load_repairs.h"
#include "openflipper/types/mesh_arrays.h"

namespace of {

struct MeshInfo {
    size_t vertices = 0;             // all vertices, referenced or not
    size_t edges = 0;                // distinct undirected edges
    size_t faces = 0;
    std::array<double, 3> bbox_min{0, 0, 0}, bbox_max{0, 0, 0};
    double area = 0;
    std::optional<double> volume;    // enclosed volume, for closed (no boundary, manifold) meshes
    size_t components = 0;           // face-connected through shared vertices
    size_t boundary_loops = 0;       // connected sets of boundary edges
    std::optional<int> genus;        // from the Euler characteristic; manifold meshes only
    size_t non_manifold_edges = 0;   // edges with more than two faces
    // Vertices whose faces do not form one consistently oriented fan (more
    // than one fan, or two faces running an edge at it the same way): what
    // a halfedge mesh cannot hold without copying the vertex.
    size_t non_manifold_vertices = 0;
    size_t unreferenced_vertices = 0;
    LoadRepairs load_repairs;  // of a mesh object: what its load repaired (mesh_object_info.h)
};

// a.face_indices must be < a.n_vertices(). O((V + F) log F).
MeshInfo compute_mesh_info(const MeshArrays& a);

}  // namespace of

#pragma once
// Incidences of a cell complex beyond what Faces holds (the cell of each
// half-face): the cells around each vertex and the faces around each
// edge, as CSR arrays, built in parallel on first use.
#include "openflipper/types/volume/volume_topology.h"

namespace of::volume {

struct Adjacency {
    IndexArray vertex_cell_offsets;  // V + 1 into vertex_cells
    IndexArray vertex_cells;         // ascending per vertex
    IndexArray edge_face_offsets;    // E + 1 into edge_faces
    IndexArray edge_faces;           // ascending per edge
};

// Vertices of each cell (every vertex once, in the order its half-faces
// reach it) as CSR arrays.
void cell_vertex_sets(const Faces& faces, IndexArray& offsets, IndexArray& vertices);

Adjacency build_adjacency(const Faces& faces, const Edges& edges, size_t n_vertices);

}  // namespace of::volume

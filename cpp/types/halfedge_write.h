#pragma once
// Part of build_mesh (mesh_build.cpp): normals computed from the corner
// arrays and a linked CornerTopology written straight into an OpenMesh
// mesh's arrays, both in parallel. The caller sizes the mesh for its
// vertices and faces first (resize_on_huge_pages(mesh, n_vertices, 0, n_faces)).
#include "openflipper/types/corner_topology.h"
#include "openflipper/types/mesh_traits.h"

namespace of {

// Face normals as OpenMesh's calc_face_normal (bit for bit: the triangle
// formula for TriMesh, Newell's method for PolyMesh) and, when
// vertex_normals is set, vertex normals as its update_vertex_normals (the
// normalised sum of the adjacent face normals, summed in face order).
// Needs only the points, not the connectivity.
// mesh.resize(nv, ne, nf) (no count may shrink), with transparent huge
// pages asked for before the new storage is first written: the items' own
// arrays (edges and faces; vertices are 4 bytes each) and the normal and
// status properties: fresh memory faulted in 4 KiB at a time is a large
// part of a big build.
template <class Mesh>
void resize_on_huge_pages(Mesh& mesh, size_t nv, size_t ne, size_t nf);

template <class Mesh>
void normals_from_corners(Mesh& mesh, const CleanFaces& c, const CornerTopology& t, bool vertex_normals);

// Every halfedge, vertex and face handle. Frees t's stars (back to
// recycled_blocks, for the next build) before it allocates the edges.
template <class Mesh>
void write_connectivity(Mesh& mesh, const CleanFaces& c, CornerTopology& t);

extern template void resize_on_huge_pages(TriMesh&, size_t, size_t, size_t);
extern template void resize_on_huge_pages(PolyMesh&, size_t, size_t, size_t);
extern template void normals_from_corners(TriMesh&, const CleanFaces&, const CornerTopology&, bool);
extern template void normals_from_corners(PolyMesh&, const CleanFaces&, const CornerTopology&, bool);
extern template void write_connectivity(TriMesh&, const CleanFaces&, CornerTopology&);
extern template void write_connectivity(PolyMesh&, const CleanFaces&, CornerTopology&);

}  // namespace of

#pragma once
// The bulk of a binary PLY body: fixed-size vertex rows, and faces in the
// common layout (`list uchar int|uint vertex_indices` alone, every count 3),
// read by tight loops in parallel chunks. ply_binary.cpp calls them after
// checking the rows are in the file; everything else (lists in vertices,
// other face layouts, errors) stays with its general reader.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "openflipper/plugins/file_ply/ply_elements.h"
#include "openflipper/types/face_clean.h"

namespace of::io {

// Stores e.count rows of e (fixed_size) starting at rows into targets (one
// per property, as prepare_vertex_targets returns them).
void read_vertex_rows(const char* rows, const PlyElement& e, bool big_endian, const std::vector<PlyTarget>& targets);

// Whether e is a face element of only `list uchar int|uint` (13-byte rows
// when every count is 3).
bool triangle_layout(const PlyElement& e);
// Reads n rows of that layout at rows (13 * n bytes, checked by the caller)
// into m's face arrays, which must be empty, and sets *facts (what
// scan_faces would find). Returns false, the arrays left empty (capacity
// kept), when a count is not 3 or an index is not below n_vertices, for the
// general reader to read or report.
bool read_triangle_rows(const char* rows, size_t n, bool big_endian, uint64_t n_vertices, MeshArrays& m, FaceFacts* facts);

}  // namespace of::io

#pragma once
// What the PLY reader understands of the elements it reads, and the
// element readers for both encodings. `vertex` (positions, normals,
// colors, texture coordinates, radius), `face` (a vertex_indices or
// vertex_index list, colors) and `tristrips` (a vertex_indices list with -1
// restarts) are read; every other element and property is skipped.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "openflipper/plugins/file_ply/ply_header.h"
#include "openflipper/types/face_clean.h"
#include "openflipper/types/mesh_arrays.h"

namespace of::io {

struct PlyData {
    MeshArrays mesh;
    std::vector<float> radii;
    size_t short_faces = 0;  // faces with fewer than 3 vertices, skipped
    std::optional<FaceFacts> face_facts;  // when the whole face arrays came from the triangle fast path
};

// Where one scalar property goes: an array slot per row, scaled (colors).
struct PlyTarget {
    double* d = nullptr;
    float* f = nullptr;
    size_t stride = 0;
    double scale = 1.0;
    bool used() const { return d || f; }
    void store(size_t row, double v) const {
        if (d)
            d[row * stride] = v * scale;
        else if (f)
            f[row * stride] = float(v * scale);
    }
};

// Sizes the vertex arrays of data for e.count rows and returns one target
// per property of e (unused for those the reader ignores). The count must
// have been checked against the file size.
std::vector<PlyTarget> prepare_vertex_targets(const PlyElement& e, PlyData& data);
// Per property of a face element: which color component it holds (-1 for
// none) and the scale to 0..1; the index of the vertex-index list in *list.
struct PlyColorSlot {
    int component = -1;
    double scale = 1.0;
};
std::vector<PlyColorSlot> face_color_slots(const PlyElement& e, int* list);
// The index list of a tristrips element, or -1.
int strip_list(const PlyElement& e);

// Appends the triangles of one strip (no restarts inside) to mesh, dropping
// the degenerate ones strips use to turn corners.
void add_strip_triangles(const std::vector<int64_t>& strip, MeshArrays& mesh);

// Read every element of the body; throw FileFormatError with a line (ASCII)
// or byte offset (binary).
void read_ply_ascii(const std::string& path, const char* file_begin, const char* end, const PlyHeader& h, PlyData& data);
void read_ply_binary(const std::string& path, const char* file_begin, const char* end, const PlyHeader& h, PlyData& data);

}  // namespace of::io

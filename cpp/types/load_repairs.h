#pragma once
// LoadRepairs: what reading a file changed so that a halfedge mesh can hold
// it. Files from other programs break the rules; their data is kept, and
// what had to change is counted here (m.info()['load_repairs']) and said in
// one warning when the mesh is built.
#include <cstddef>
#include <string>

namespace of {

struct LoadRepairs {
    size_t split_vertices = 0;  // copies of file vertices added for faces the mesh could not attach (non-manifold input)
    size_t dropped_faces = 0;   // faces with fewer than 3 distinct vertices
    size_t split_polygons = 0;  // polygons that repeat a vertex, split there into simple polygons

    bool any() const { return split_vertices || dropped_faces || split_polygons; }
    LoadRepairs& operator+=(const LoadRepairs& o) {
        split_vertices += o.split_vertices;
        dropped_faces += o.dropped_faces;
        split_polygons += o.split_polygons;
        return *this;
    }
    friend bool operator==(const LoadRepairs&, const LoadRepairs&) = default;
};

// "split_vertices=18 (...), dropped_faces=56 (...), split_polygons=0 (...)", for the build's warning.
inline std::string describe(const LoadRepairs& r) {
    return "split_vertices=" + std::to_string(r.split_vertices) +
           " (non-manifold input: vertices copied so that the mesh can hold their faces), dropped_faces=" +
           std::to_string(r.dropped_faces) + " (fewer than 3 distinct vertices), split_polygons=" +
           std::to_string(r.split_polygons) + " (polygons that repeat a vertex, split into simple polygons)";
}

}  // namespace of

#include "volume_draw.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "openflipper/render/gpu_geometry.h"
#include "openflipper/types/volume/volume_view.h"

namespace of::volume {

namespace {

using V3 = std::array<double, 3>;

V3 point(const VolumeMeshObject& vm, int32_t v) {
    const double* p = &vm.points()[3 * size_t(v)];
    return {p[0], p[1], p[2]};
}

// Newell's normal of a polygon (any winding, robust for non-planar loops); not normalized.
template <class Corner>
V3 newell(size_t n, Corner corner) {
    V3 nrm{0, 0, 0};
    for (size_t i = 0; i < n; ++i) {
        const V3 a = corner(i), b = corner((i + 1) % n);
        nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    return nrm;
}

V3 unit(V3 v) {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0)
        for (double& x : v) x /= l;
    return v;
}

class Soup {
public:
    explicit Soup(DrawParts& d) : d_(d) {}
    uint32_t add(const V3& p, const V3& n, int32_t vertex, int32_t face, int32_t cell) {
        for (int k = 0; k < 3; ++k) d_.positions.push_back(float(p[size_t(k)])), d_.normals.push_back(float(n[size_t(k)]));
        d_.vertex.push_back(vertex);
        d_.face.push_back(face);
        d_.cell.push_back(cell);
        return uint32_t(d_.vertex.size() - 1);
    }
    // A polygon of n drawn vertices from `first`: fan triangles and its outline.
    void polygon(uint32_t first, size_t n, int32_t face) {
        for (size_t i = 1; i + 1 < n; ++i) {
            d_.triangles.insert(d_.triangles.end(), {first, first + uint32_t(i), first + uint32_t(i + 1)});
            d_.triangle_face.push_back(uint32_t(face));
        }
        for (size_t i = 0; i < n; ++i) d_.edges.insert(d_.edges.end(), {first + uint32_t(i), first + uint32_t((i + 1) % n)});
    }

private:
    DrawParts& d_;
};

IndexRange since(size_t first, size_t end) { return {uint32_t(first), uint32_t(end - first)}; }

}  // namespace

DrawParts build_draw_parts(const VolumeMeshObject& vm, double shrink, bool with_shrunk) {
    DrawParts d;
    Soup soup(d);
    const size_t nv = vm.n_vertices();
    for (size_t v = 0; v < nv; ++v) soup.add(point(vm, int32_t(v)), {0, 0, 0}, int32_t(v), -1, -1);
    d.points = {0, uint32_t(nv)};
    if (vm.n_cells() == 0) return d;

    const Faces& faces = *vm.faces();
    const std::vector<CutSide> side = classify_cells(vm);
    auto kept = [&](int32_t c) { return c != kNone && side[size_t(c)] != CutSide::Removed; };

    // Surface: faces with a kept cell on exactly one side, seen from outside that cell
    // (a half-face points into its cell, so the other half-face's loop faces out).
    std::vector<int32_t> drawn;  // outward half-faces
    for (size_t f = 0; f < faces.n_faces(); ++f) {
        const bool in0 = kept(faces.halfface_cell[2 * f]), in1 = kept(faces.halfface_cell[2 * f + 1]);
        if (in0 != in1) drawn.push_back(int32_t(2 * f + (in0 ? 1 : 0)));
    }
    std::vector<V3> smooth(nv, V3{0, 0, 0});
    for (int32_t h : drawn) {
        const size_t n = faces.face_size(size_t(h >> 1));
        const V3 fn = newell(n, [&](size_t i) { return point(vm, faces.halfface_vertex(h, i)); });
        for (size_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) smooth[size_t(faces.halfface_vertex(h, i))][size_t(k)] += fn[size_t(k)];
    }
    const size_t tri0 = d.triangles.size(), edge0 = d.edges.size();
    for (int32_t h : drawn) {
        const int32_t f = h >> 1, cell = faces.halfface_cell[size_t(h ^ 1)];
        const size_t n = faces.face_size(size_t(f));
        const uint32_t first = uint32_t(d.vertex.size());
        for (size_t i = 0; i < n; ++i) {
            const int32_t v = faces.halfface_vertex(h, i);
            soup.add(point(vm, v), unit(smooth[size_t(v)]), v, f, cell);
        }
        soup.polygon(first, n, f);
    }
    d.surface_triangles = since(tri0, d.triangles.size());
    d.surface_edges = since(edge0, d.edges.size());
    if (!with_shrunk) return d;

    // Shrunk cells: each kept cell's faces scaled about the centroid of its vertices.
    const size_t tri1 = d.triangles.size(), edge1 = d.edges.size();
    std::vector<int32_t> verts;
    for (size_t c = 0; c < faces.n_cells(); ++c) {
        if (!kept(int32_t(c))) continue;
        verts.clear();
        for (int32_t h : faces.cell(c))
            for (size_t i = 0; i < faces.face_size(size_t(h >> 1)); ++i) verts.push_back(faces.halfface_vertex(h, i));
        std::sort(verts.begin(), verts.end());
        verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
        V3 centroid{0, 0, 0};
        for (int32_t v : verts)
            for (int k = 0; k < 3; ++k) centroid[size_t(k)] += point(vm, v)[size_t(k)] / double(verts.size());
        auto scaled = [&](int32_t v) {
            V3 p = point(vm, v);
            for (int k = 0; k < 3; ++k) p[size_t(k)] = centroid[size_t(k)] + shrink * (p[size_t(k)] - centroid[size_t(k)]);
            return p;
        };
        for (int32_t in : faces.cell(c)) {
            const int32_t h = in ^ 1, f = h >> 1;  // outward
            const size_t n = faces.face_size(size_t(f));
            const V3 fn = unit(newell(n, [&](size_t i) { return scaled(faces.halfface_vertex(h, i)); }));
            const uint32_t first = uint32_t(d.vertex.size());
            for (size_t i = 0; i < n; ++i) {
                const int32_t v = faces.halfface_vertex(h, i);
                soup.add(scaled(v), fn, v, f, int32_t(c));
            }
            soup.polygon(first, n, f);
        }
    }
    d.shrunk_triangles = since(tri1, d.triangles.size());
    d.shrunk_edges = since(edge1, d.edges.size());
    return d;
}

std::vector<uint32_t> draw_colors(const VolumeMeshObject& vm, const DrawParts& d) {
    const std::vector<float>& cc = vm.cell_colors();
    const bool cell_colors = !cc.empty() && cc.size() == 4 * vm.n_cells();
    const auto& sv = vm.selection_mask(Entity::Vertex);
    const auto& sf = vm.selection_mask(Entity::Face);
    const auto& sc = vm.selection_mask(Entity::Cell);
    auto any_set = [](const std::vector<uint8_t>& m) { return std::find(m.begin(), m.end(), uint8_t(1)) != m.end(); };
    if (!cell_colors && !any_set(sv) && !any_set(sf) && !any_set(sc)) return {};
    auto on = [](const std::vector<uint8_t>& m, int32_t i) { return i >= 0 && size_t(i) < m.size() && m[size_t(i)]; };
    const Material material;
    const uint32_t base = pack_rgba8(material.base_color[0], material.base_color[1], material.base_color[2], 1.0f);
    const uint32_t selected = pack_rgba8(material.selection_color[0], material.selection_color[1], material.selection_color[2], 1.0f);
    std::vector<uint32_t> out(d.vertex.size(), base);
    for (size_t i = 0; i < out.size(); ++i) {
        const int32_t c = d.cell[i];
        if (cell_colors && c >= 0) {
            const float* p = &cc[4 * size_t(c)];
            out[i] = pack_rgba8(p[0], p[1], p[2], p[3]);
        }
        if (on(sv, d.vertex[i]) || on(sf, d.face[i]) || on(sc, c)) out[i] = selected;
    }
    return out;
}

std::vector<uint32_t> selected_edge_pairs(const VolumeMeshObject& vm) {
    const auto& se = vm.selection_mask(Entity::Edge);
    std::vector<uint32_t> out;
    if (std::find(se.begin(), se.end(), uint8_t(1)) == se.end()) return out;
    const Edges& edges = *vm.edges();
    for (size_t e = 0; e < se.size() && e < edges.n_edges(); ++e)
        if (se[e]) out.insert(out.end(), {uint32_t(edges.edges[2 * e]), uint32_t(edges.edges[2 * e + 1])});
    return out;
}

}  // namespace of::volume

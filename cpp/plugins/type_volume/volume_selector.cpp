#include "volume_selector.h"

#include <algorithm>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"
#include "openflipper/selection/mesh_bvh.h"
#include "openflipper/selection/selectors.h"
#include "openflipper/selection/visibility.h"
#include "openflipper/types/volume/volume_adjacency.h"
#include "openflipper/types/volume/volume_info.h"
#include "volume_draw.h"

namespace of::volume {

namespace {

using sel::Mat4;
using sel::PickHit;
using sel::Ray;
using sel::SelectionRequest;
using sel::Vec3;
using sel::ViewParams;

Entity entity_of(const std::string& primitive) {
    if (primitive == "vertex") return Entity::Vertex;
    if (primitive == "edge") return Entity::Edge;
    if (primitive == "face") return Entity::Face;
    if (primitive == "cell") return Entity::Cell;
    throw InvalidInput("volume meshes have no primitive '" + primitive + "' (vertex, edge, face, cell)");
}

const VolumeMeshObject& volume_of(const DataObject& o) {
    const auto* vm = as_volume_mesh(&o);
    if (!vm) throw InvalidInput("volume mesh selection: not a volume mesh: a " + o.type_name());
    return *vm;
}

// Representative points of a primitive's elements, 3 doubles each.
std::vector<double> representatives(const VolumeMeshObject& vm, Entity e) {
    const auto& pts = vm.points();
    if (e == Entity::Vertex) return {pts.begin(), pts.end()};
    std::vector<double> out;
    auto mean = [&](auto begin, auto end) {
        double c[3] = {0, 0, 0};
        const double n = double(end - begin);
        for (auto it = begin; it != end; ++it)
            for (size_t k = 0; k < 3; ++k) c[k] += pts[3 * size_t(*it) + k] / n;
        out.insert(out.end(), c, c + 3);
    };
    if (e == Entity::Edge) {
        const auto& edges = vm.edges()->edges;
        for (size_t i = 0; i + 1 < edges.size(); i += 2) mean(edges.begin() + long(i), edges.begin() + long(i + 2));
        return out;
    }
    const Faces& faces = *vm.faces();
    if (e == Entity::Face) {
        for (size_t f = 0; f < faces.n_faces(); ++f)
            mean(faces.face_vertices.begin() + faces.face_offsets[f], faces.face_vertices.begin() + faces.face_offsets[f + 1]);
        return out;
    }
    IndexArray offsets, vertices;
    cell_vertex_sets(faces, offsets, vertices);
    for (size_t c = 0; c + 1 < offsets.size(); ++c) mean(vertices.begin() + offsets[c], vertices.begin() + offsets[c + 1]);
    return out;
}

// Möller-Trumbore: the ray parameter of the hit of triangle (a, b, c), or a negative value.
double intersect(const Ray& r, const float* a, const float* b, const float* c, double& u, double& v) {
    double e1[3], e2[3], s[3];
    for (size_t k = 0; k < 3; ++k) e1[k] = double(b[k]) - a[k], e2[k] = double(c[k]) - a[k], s[k] = r.origin[k] - a[k];
    const Vec3& d = r.direction;
    const double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
    const double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    if (std::abs(det) < 1e-300) return -1;
    u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
    const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
    v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
    if (u < 0 || v < 0 || u + v > 1) return -1;
    return (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
}

double distance2(const Vec3& a, const double* b) {
    double s = 0;
    for (size_t k = 0; k < 3; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
    return s;
}

// The edge of face f between mesh vertices a and b (kNone if they are not neighbours on it).
int32_t face_edge(const VolumeMeshObject& vm, int32_t f, int32_t a, int32_t b) {
    const Faces& faces = *vm.faces();
    const Edges& edges = *vm.edges();
    const auto loop = faces.face(size_t(f));
    for (size_t k = 0; k < loop.size(); ++k) {
        const int32_t p = loop[k], q = loop[(k + 1) % loop.size()];
        if ((p == a && q == b) || (p == b && q == a)) return edges.face_halfedges[size_t(faces.face_offsets[size_t(f)]) + k] >> 1;
    }
    return kNone;
}

class VolumeSelector final : public sel::Selector {
public:
    std::vector<std::string> primitives() const override { return {"vertex", "edge", "face", "cell"}; }
    std::vector<std::string> metaphors(const std::string&) const override {
        return {"toggle", "surface_lasso", "volume_lasso", "sphere", "component"};
    }

    std::span<uint8_t> mask(DataObject& obj, const std::string& primitive) const override {
        auto* vm = as_volume_mesh(&obj);
        if (!vm) throw InvalidInput("volume mesh selection: not a volume mesh: a " + obj.type_name());
        const Entity e = entity_of(primitive);
        uint8_t* p = vm->selection_data(e);
        return {p, p ? vm->entity_count(e) : 0};
    }

    std::optional<PickHit> pick(const DataObject& obj, const Ray& ray, const ViewParams&, double, double) const override {
        const VolumeMeshObject& vm = volume_of(obj);
        const DrawParts d = build_draw_parts(vm, kCellShrink, false);
        const uint32_t* tri = d.triangles.data();
        int64_t best = -1;
        double bt = 1e300, bu = 0, bv = 0;
        for (size_t t = 0; t < d.surface_triangles.count / 3; ++t) {
            double u, v;
            const uint32_t* i = tri + 3 * t;
            const double at = intersect(ray, &d.positions[3 * i[0]], &d.positions[3 * i[1]], &d.positions[3 * i[2]], u, v);
            if (at >= 0 && at < bt) best = int64_t(t), bt = at, bu = u, bv = v;
        }
        if (best < 0) return std::nullopt;
        PickHit h;
        h.t = bt;
        for (size_t k = 0; k < 3; ++k) h.point[k] = ray.origin[k] + bt * ray.direction[k];
        h.barycentric = {1 - bu - bv, bu, bv};
        const uint32_t first = tri[3 * size_t(best)];  // the fan's first corner: its polygon starts there
        h.face = d.face[first];
        const int64_t cell = d.cell[first];
        h.elements["cell"] = cell;
        h.elements["face"] = h.face;
        // The polygon's corners follow its first one in the soup, as long as they show the same face.
        uint32_t n = 0;
        while (first + n < d.face.size() && d.face[first + n] == h.face && d.cell[first + n] == cell) ++n;
        double bd = 1e300, be = 1e300;
        for (uint32_t k = 0; k < n; ++k) {
            const float* p = &d.positions[3 * size_t(first + k)];
            const double q[3] = {p[0], p[1], p[2]};
            const double dv = distance2(h.point, q);
            if (dv < bd) bd = dv, h.vertex = d.vertex[first + k];
            // distance to the polygon edge k -> k+1
            const float* r = &d.positions[3 * size_t(first + (k + 1) % n)];
            double e[3], w[3];
            for (size_t c = 0; c < 3; ++c) e[c] = double(r[c]) - p[c], w[c] = h.point[c] - p[c];
            const double ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
            const double s = ee > 0 ? std::clamp((w[0] * e[0] + w[1] * e[1] + w[2] * e[2]) / ee, 0.0, 1.0) : 0.0;
            double de = 0;
            for (size_t c = 0; c < 3; ++c) de += (w[c] - s * e[c]) * (w[c] - s * e[c]);
            if (de < be) be = de, h.edge = face_edge(vm, h.face, d.vertex[first + k], d.vertex[first + (k + 1) % n]);
        }
        h.elements["vertex"] = h.vertex;
        h.elements["edge"] = h.edge;
        return h;
    }

    std::vector<int64_t> select(DataObject& obj, const SelectionRequest& r) const override {
        const VolumeMeshObject& vm = volume_of(obj);
        const Entity e = entity_of(r.primitive);
        const ViewParams& view = *r.view;
        const Mat4 mvp = sel::mul(view.projection, sel::mul(view.view, world_transform(obj)));
        std::vector<int64_t> out;
        if (r.metaphor == "volume_lasso" || r.metaphor == "surface_lasso") {
            const bool surface = r.metaphor == "surface_lasso";
            const Entity probe = surface && e == Entity::Cell ? Entity::Face : e;  // a cell shows through its faces
            const std::vector<double> reps = representatives(vm, probe);
            std::vector<uint8_t> in(reps.size() / 3);
            sel::volume_lasso(in.data(), reps.data(), in.size(), 3, mvp, view.width, view.height, r.polygon.data(),
                              r.polygon.size() / 2);
            if (surface) hide_occluded(vm, probe, in, reps, mvp, view);
            if (e == Entity::Cell && surface) return cells_of_faces(vm, in);
            for (size_t i = 0; i < in.size(); ++i)
                if (in[i]) out.push_back(int64_t(i));
            return out;
        }
        const Ray ray = sel::to_object(sel::window_ray(view, (*r.point)[0], (*r.point)[1]), world_transform(obj));
        const auto hit = pick(obj, ray, view, (*r.point)[0], (*r.point)[1]);
        if (!hit) return out;
        if (r.metaphor == "toggle") {
            const int64_t i = hit->elements.at(r.primitive);
            return i < 0 ? out : std::vector<int64_t>{i};
        }
        if (r.metaphor == "component") return component_elements(vm, e, int32_t(hit->elements.at("cell")));
        // sphere
        const std::vector<double> reps = representatives(vm, e);
        const double r2 = *r.radius * *r.radius;
        for (size_t i = 0; i < reps.size() / 3; ++i)
            if (distance2(hit->point, &reps[3 * i]) <= r2) out.push_back(int64_t(i));
        return out;
    }

private:
    // Keeps the candidates that lie on the drawn surface and that it does not hide.
    static void hide_occluded(const VolumeMeshObject& vm, Entity e, std::vector<uint8_t>& in, const std::vector<double>& reps,
                              const Mat4& mvp, const ViewParams& view) {
        const DrawParts d = build_draw_parts(vm, kCellShrink, false);
        std::vector<uint8_t> on(in.size(), 0);
        for (size_t i = d.points.count; i < d.vertex.size(); ++i) {
            if (e == Entity::Vertex) on[size_t(d.vertex[i])] = 1;
            if (e == Entity::Face) on[size_t(d.face[i])] = 1;
        }
        if (e == Entity::Edge) {
            const uint32_t* ed = d.edges.data() + d.surface_edges.first;
            for (size_t k = 0; k + 1 < d.surface_edges.count; k += 2) {
                const int32_t edge = face_edge(vm, d.face[ed[k]], d.vertex[ed[k]], d.vertex[ed[k + 1]]);
                if (edge != kNone) on[size_t(edge)] = 1;
            }
        }
        for (size_t i = 0; i < in.size(); ++i) in[i] &= on[i];
        const size_t n_tris = d.surface_triangles.count / 3;
        if (n_tris == 0) return;
        std::vector<double> pts(d.positions.begin(), d.positions.end());
        const sel::TriangleBvh bvh(pts.data(), pts.size() / 3, d.triangles.data(), n_tris);
        const BoundingBox box = vm.bounding_box();
        double diag = 0;
        for (size_t k = 0; k < 3; ++k) diag += (box.max[k] - box.min[k]) * (box.max[k] - box.min[k]);
        const sel::VisibilityMesh mesh{pts.data(), pts.size() / 3, d.triangles.data(), n_tris, &bvh};
        sel::filter_visible(in.data(), reps.data(), in.size(), 3, mvp, view.width, view.height, mesh,
                            sel::kVisibilityEpsilon * std::sqrt(diag));
    }

    // The cells on either side of the marked faces that are kept by the cut (a drawn face shows one).
    static std::vector<int64_t> cells_of_faces(const VolumeMeshObject& vm, const std::vector<uint8_t>& faces_in) {
        const DrawParts d = build_draw_parts(vm, kCellShrink, false);
        std::vector<int64_t> out;
        for (size_t i = d.points.count; i < d.vertex.size(); ++i)
            if (faces_in[size_t(d.face[i])]) out.push_back(d.cell[i]);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    // The elements of the cells in cell c's component.
    static std::vector<int64_t> component_elements(const VolumeMeshObject& vm, Entity e, int32_t c) {
        std::vector<int64_t> out;
        if (c < 0) return out;
        const std::vector<int32_t> comp = cell_components(vm);
        const Faces& faces = *vm.faces();
        const auto edges = vm.edges();
        std::vector<uint8_t> mark(vm.entity_count(e), 0);
        for (size_t k = 0; k < comp.size(); ++k) {
            if (comp[k] != comp[size_t(c)]) continue;
            if (e == Entity::Cell) {
                mark[k] = 1;
                continue;
            }
            for (int32_t h : faces.cell(k)) {
                const size_t f = size_t(h >> 1);
                if (e == Entity::Face) mark[f] = 1;
                for (int32_t p = faces.face_offsets[f]; p < faces.face_offsets[f + 1]; ++p) {
                    if (e == Entity::Vertex) mark[size_t(faces.face_vertices[size_t(p)])] = 1;
                    if (e == Entity::Edge) mark[size_t(edges->face_halfedges[size_t(p)] >> 1)] = 1;
                }
            }
        }
        for (size_t i = 0; i < mark.size(); ++i)
            if (mark[i]) out.push_back(int64_t(i));
        return out;
    }
};

}  // namespace

std::shared_ptr<const sel::Selector> volume_selector() { return std::make_shared<VolumeSelector>(); }

}  // namespace of::volume

// The mesh selector: vertices, edges, halfedges and faces of TriangleMesh
// and PolyMesh objects, with every standard metaphor.
//
// Representative points for lassos: a vertex's position, an edge's (and
// its halfedges') midpoint, a face's centroid. Region metaphors (sphere,
// flood fill, component, boundary) build a vertex, face or halfedge region
// and convert it: edges need both end vertices in a vertex region, faces
// all their vertices; from a face region, vertices/edges/halfedges are those
// of its faces; from a boundary loop, the loop's vertices, edges, boundary
// halfedges and the faces along it.
#include <algorithm>
#include <cmath>
#include <deque>

#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"
#include "openflipper/selection/mesh_bvh.h"
#include "openflipper/selection/selector.h"
#include "openflipper/selection/selectors.h"
#include "openflipper/selection/visibility.h"

namespace of::sel {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

enum class Prim { Vertex, Edge, Halfedge, Face };

Prim parse_prim(const std::string& p) {
    if (p == "vertex") return Prim::Vertex;
    if (p == "edge") return Prim::Edge;
    if (p == "halfedge") return Prim::Halfedge;
    if (p == "face") return Prim::Face;
    throw InvalidInput("meshes have no primitive type '" + p + "' (has: vertex, edge, halfedge, face)");
}

// Indices of the set entries, ascending: counted, then written, per fixed
// chunk in parallel.
std::vector<int64_t> nonzero(const std::vector<uint8_t>& m) {
    constexpr size_t kChunk = 65536;
    const size_t n_chunks = (m.size() + kChunk - 1) / kChunk;
    std::vector<size_t> offset(n_chunks + 1, 0);
    parallel_for_ranges(n_chunks, 1, [&](size_t b, size_t e) {
        for (size_t c = b; c < e; ++c) {
            size_t n = 0;
            for (size_t i = c * kChunk; i < std::min(m.size(), (c + 1) * kChunk); ++i) n += m[i] != 0;
            offset[c + 1] = n;
        }
    });
    for (size_t c = 0; c < n_chunks; ++c) offset[c + 1] += offset[c];
    std::vector<int64_t> out(offset.back());
    parallel_for_ranges(n_chunks, 1, [&](size_t b, size_t e) {
        for (size_t c = b; c < e; ++c) {
            int64_t* o = out.data() + offset[c];
            for (size_t i = c * kChunk; i < std::min(m.size(), (c + 1) * kChunk); ++i)
                if (m[i]) *o++ = int64_t(i);  // a branch-free store could land in the next chunk's first slot
        }
    });
    return out;
}

inline double dist2(const OpenMesh::Vec3d& a, const Vec3& b) {
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

double segment_dist2(const OpenMesh::Vec3d& a, const OpenMesh::Vec3d& b, const Vec3& p) {
    OpenMesh::Vec3d pp(p[0], p[1], p[2]);
    OpenMesh::Vec3d ab = b - a;
    double l2 = ab.sqrnorm();
    double t = l2 > 0 ? std::clamp(OpenMesh::dot(pp - a, ab) / l2, 0.0, 1.0) : 0.0;
    return (a + ab * t - pp).sqrnorm();
}

template <class Obj>
class MeshSelector final : public Selector {
public:
    using Mesh = typename Obj::Mesh;

    std::vector<std::string> primitives() const override { return {"vertex", "edge", "halfedge", "face"}; }
    std::vector<std::string> metaphors(const std::string&) const override {
        return {"toggle", "surface_lasso", "volume_lasso", "sphere", "flood_fill", "boundary", "component"};
    }

    static Obj& cast(DataObject& o) { return static_cast<Obj&>(o); }
    static const Obj& cast(const DataObject& o) { return static_cast<const Obj&>(o); }

    std::span<uint8_t> mask(DataObject& obj, const std::string& primitive) const override {
        Obj& o = cast(obj);
        const Mesh& m = o.mesh();
        switch (parse_prim(primitive)) {
            case Prim::Vertex: return {o.vertex_selection_data(), m.n_vertices()};
            case Prim::Edge: return {o.edge_selection_data(), m.n_edges()};
            case Prim::Halfedge: return {o.halfedge_selection_data(), m.n_halfedges()};
            case Prim::Face: return {o.face_selection_data(), m.n_faces()};
        }
        return {};
    }

    // Object-space hit (point not transformed).
    std::optional<PickHit> pick(const DataObject& obj, const Ray& ray, const ViewParams&, double, double) const override {
        const Obj& o = cast(obj);
        const Mesh& m = o.mesh();
        if (m.n_faces() == 0) return std::nullopt;
        auto b = mesh_bvh(o);
        auto h = b->bvh->intersect(ray, 0.0, 1.0);
        if (h.triangle < 0) return std::nullopt;
        PickHit hit;
        hit.t = h.t;
        const uint32_t* tri = &b->triangles[3 * size_t(h.triangle)];
        hit.barycentric = {1.0 - h.u - h.v, h.u, h.v};
        OpenMesh::Vec3d p(0, 0, 0);
        for (int k = 0; k < 3; ++k) p += m.point(VertexHandle(int(tri[k]))) * hit.barycentric[size_t(k)];
        hit.point = {p[0], p[1], p[2]};
        FaceHandle f(b->tri_face[size_t(h.triangle)]);
        hit.face = f.idx();
        double bv = 1e300, be = 1e300;
        for (auto fh : m.fh_range(f)) {
            VertexHandle v = m.to_vertex_handle(fh);
            double dv = dist2(m.point(v), hit.point);
            if (dv < bv) bv = dv, hit.vertex = v.idx();
            double de = segment_dist2(m.point(m.from_vertex_handle(fh)), m.point(v), hit.point);
            if (de < be) be = de, hit.edge = m.edge_handle(fh).idx(), hit.halfedge = fh.idx();
        }
        return hit;
    }

    std::vector<int64_t> select(DataObject& obj, const SelectionRequest& r) const override {
        Obj& o = cast(obj);
        Prim prim = parse_prim(r.primitive);
        const ViewParams& view = *r.view;
        if (r.metaphor == "volume_lasso" || r.metaphor == "surface_lasso")
            return lasso(o, prim, view, r.polygon, r.metaphor == "surface_lasso");
        Ray ray = to_object(window_ray(view, (*r.point)[0], (*r.point)[1]), world_transform(o));
        auto hit = pick(o, ray, view, 0, 0);
        if (!hit) return {};
        const Mesh& m = o.mesh();
        if (r.metaphor == "toggle") {
            int64_t i = prim == Prim::Vertex ? hit->vertex : prim == Prim::Edge ? hit->edge
                      : prim == Prim::Halfedge ? hit->halfedge : hit->face;
            return {i};
        }
        if (r.metaphor == "sphere") return from_vertex_region(m, sphere_region(m, *hit, *r.radius), prim);
        if (r.metaphor == "flood_fill")
            return from_face_region(m, flood_fill(m, int(hit->face), r.max_angle.value_or(30.0)), prim);
        if (r.metaphor == "component") return from_face_region(m, component(m, int(hit->face)), prim);
        if (r.metaphor == "boundary") return boundary(m, hit->point, prim);
        throw InvalidInput("unknown metaphor '" + r.metaphor + "'");
    }

    // -- metaphors ------------------------------------------------------------
    std::vector<int64_t> lasso(Obj& o, Prim prim, const ViewParams& view, const std::vector<double>& polygon,
                               bool visible_only) const {
        const Mesh& m = o.mesh();
        Mat4 mvp = mul(view.projection, mul(view.view, world_transform(o)));
        std::vector<double> reps;
        const double* pts = m.n_vertices() ? m.points()[0].data() : nullptr;
        size_t n = 0;
        if (prim == Prim::Vertex) {
            n = m.n_vertices();
        } else if (prim == Prim::Edge || prim == Prim::Halfedge) {
            n = m.n_edges();
            reps.resize(3 * n);
            parallel_for_ranges(n, 16384, [&](size_t b, size_t e) {
                for (size_t i = b; i < e; ++i) {
                    HalfedgeHandle h = m.halfedge_handle(EdgeHandle(int(i)), 0);
                    auto c = (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h))) * 0.5;
                    reps[3 * i] = c[0], reps[3 * i + 1] = c[1], reps[3 * i + 2] = c[2];
                }
            });
            pts = reps.data();
        } else {
            n = m.n_faces();
            reps.resize(3 * n);
            parallel_for_ranges(n, 16384, [&](size_t b, size_t e) {
                for (size_t i = b; i < e; ++i) {
                    OpenMesh::Vec3d c(0, 0, 0);
                    int k = 0;
                    for (auto v : m.fv_range(FaceHandle(int(i)))) c += m.point(v), ++k;
                    if (k) c /= double(k);
                    reps[3 * i] = c[0], reps[3 * i + 1] = c[1], reps[3 * i + 2] = c[2];
                }
            });
            pts = reps.data();
        }
        std::vector<uint8_t> in(n);
        if (visible_only && m.n_faces() > 0) {
            const auto bvh = mesh_bvh(o);
            const VisibilityMesh vm{m.points()[0].data(), m.n_vertices(), bvh->triangles.data(), bvh->tri_face.size(),
                                    bvh->bvh.get()};
            surface_lasso(in.data(), pts, n, 3, mvp, view.width, view.height, polygon.data(), polygon.size() / 2, vm,
                          kVisibilityEpsilon * bvh->diagonal);
        } else {
            volume_lasso(in.data(), pts, n, 3, mvp, view.width, view.height, polygon.data(), polygon.size() / 2);
        }
        if (prim != Prim::Halfedge) return nonzero(in);
        std::vector<int64_t> out;
        for (size_t e = 0; e < n; ++e)
            if (in[e]) out.push_back(int64_t(2 * e)), out.push_back(int64_t(2 * e + 1));
        return out;
    }

    static std::vector<uint8_t> sphere_region(const Mesh& m, const PickHit& hit, double radius) {
        std::vector<uint8_t> in(m.n_vertices(), 0);
        double r2 = radius * radius;
        std::vector<VertexHandle> stack;
        for (auto v : m.fv_range(FaceHandle(int(hit.face))))
            if (dist2(m.point(v), hit.point) <= r2 && !in[size_t(v.idx())]) in[size_t(v.idx())] = 1, stack.push_back(v);
        while (!stack.empty()) {
            VertexHandle v = stack.back();
            stack.pop_back();
            for (auto w : m.vv_range(v))
                if (!in[size_t(w.idx())] && dist2(m.point(w), hit.point) <= r2) in[size_t(w.idx())] = 1, stack.push_back(w);
        }
        return in;
    }

    static std::vector<OpenMesh::Vec3d> face_normals(const Mesh& m) {
        std::vector<OpenMesh::Vec3d> n(m.n_faces());
        parallel_for_ranges(m.n_faces(), 16384, [&](size_t b, size_t e) {
            for (size_t f = b; f < e; ++f) {
                OpenMesh::Vec3d s(0, 0, 0);  // Newell's method (exact for triangles)
                for (auto h : m.fh_range(FaceHandle(int(f)))) {
                    const auto& a = m.point(m.from_vertex_handle(h));
                    const auto& c = m.point(m.to_vertex_handle(h));
                    s += OpenMesh::cross(a, c);
                }
                double l = s.norm();
                n[f] = l > 0 ? s / l : s;
            }
        });
        return n;
    }

    // Faces reachable from `seed` across edges whose dihedral angle (between
    // the unit face normals) is at most max_angle degrees.
    static std::vector<uint8_t> flood_fill(const Mesh& m, int seed, double max_angle) {
        auto normals = face_normals(m);
        double c = std::cos(max_angle * M_PI / 180.0);
        std::vector<uint8_t> in(m.n_faces(), 0);
        std::vector<int> stack{seed};
        in[size_t(seed)] = 1;
        while (!stack.empty()) {
            int f = stack.back();
            stack.pop_back();
            for (auto h : m.fh_range(FaceHandle(f))) {
                FaceHandle g = m.opposite_face_handle(h);
                if (!g.is_valid() || in[size_t(g.idx())]) continue;
                if (OpenMesh::dot(normals[size_t(f)], normals[size_t(g.idx())]) >= c) {
                    in[size_t(g.idx())] = 1;
                    stack.push_back(g.idx());
                }
            }
        }
        return in;
    }

    // Faces connected to `seed` through shared vertices.
    static std::vector<uint8_t> component(const Mesh& m, int seed) {
        std::vector<uint8_t> in(m.n_faces(), 0), vseen(m.n_vertices(), 0);
        std::vector<int> stack{seed};
        in[size_t(seed)] = 1;
        while (!stack.empty()) {
            int f = stack.back();
            stack.pop_back();
            for (auto v : m.fv_range(FaceHandle(f))) {
                if (vseen[size_t(v.idx())]) continue;
                vseen[size_t(v.idx())] = 1;
                for (auto g : m.vf_range(v))
                    if (!in[size_t(g.idx())]) in[size_t(g.idx())] = 1, stack.push_back(g.idx());
            }
        }
        return in;
    }

    std::vector<int64_t> boundary(const Mesh& m, const Vec3& p, Prim prim) const {
        HalfedgeHandle best;
        double bd = 1e300;
        for (auto h : m.halfedges()) {
            if (!m.is_boundary(h)) continue;
            double d = segment_dist2(m.point(m.from_vertex_handle(h)), m.point(m.to_vertex_handle(h)), p);
            if (d < bd) bd = d, best = h;
        }
        if (!best.is_valid()) return {};
        std::vector<HalfedgeHandle> loop;
        HalfedgeHandle h = best;
        do {
            loop.push_back(h);
            h = m.next_halfedge_handle(h);
        } while (h != best && loop.size() <= m.n_halfedges());
        std::vector<uint8_t> mark;
        switch (prim) {
            case Prim::Vertex:
                mark.assign(m.n_vertices(), 0);
                for (auto x : loop) mark[size_t(m.to_vertex_handle(x).idx())] = 1;
                break;
            case Prim::Edge:
                mark.assign(m.n_edges(), 0);
                for (auto x : loop) mark[size_t(m.edge_handle(x).idx())] = 1;
                break;
            case Prim::Halfedge:
                mark.assign(m.n_halfedges(), 0);
                for (auto x : loop) mark[size_t(x.idx())] = 1;
                break;
            case Prim::Face:
                mark.assign(m.n_faces(), 0);
                for (auto x : loop) {
                    FaceHandle f = m.opposite_face_handle(x);
                    if (f.is_valid()) mark[size_t(f.idx())] = 1;
                }
                break;
        }
        return nonzero(mark);
    }

    // -- region conversions -----------------------------------------------------
    static std::vector<uint8_t> vertex_to(const Mesh& m, const std::vector<uint8_t>& vin, Prim prim) {
        if (prim == Prim::Vertex) return vin;
        std::vector<uint8_t> out;
        if (prim == Prim::Edge || prim == Prim::Halfedge) {
            out.assign(prim == Prim::Edge ? m.n_edges() : m.n_halfedges(), 0);
            for (auto e : m.edges()) {
                HalfedgeHandle h = m.halfedge_handle(e, 0);
                if (vin[size_t(m.from_vertex_handle(h).idx())] && vin[size_t(m.to_vertex_handle(h).idx())]) {
                    if (prim == Prim::Edge) out[size_t(e.idx())] = 1;
                    else out[size_t(2 * e.idx())] = out[size_t(2 * e.idx() + 1)] = 1;
                }
            }
        } else {
            out.assign(m.n_faces(), 0);
            for (auto f : m.faces()) {
                bool all = true;
                for (auto v : m.fv_range(f)) all = all && vin[size_t(v.idx())];
                out[size_t(f.idx())] = all;
            }
        }
        return out;
    }
    static std::vector<int64_t> from_vertex_region(const Mesh& m, const std::vector<uint8_t>& vin, Prim prim) {
        return nonzero(vertex_to(m, vin, prim));
    }

    static std::vector<uint8_t> face_to(const Mesh& m, const std::vector<uint8_t>& fin, Prim prim) {
        if (prim == Prim::Face) return fin;
        std::vector<uint8_t> out(prim == Prim::Vertex ? m.n_vertices() : prim == Prim::Edge ? m.n_edges() : m.n_halfedges(), 0);
        for (auto f : m.faces()) {
            if (!fin[size_t(f.idx())]) continue;
            for (auto h : m.fh_range(f)) {
                if (prim == Prim::Vertex) out[size_t(m.to_vertex_handle(h).idx())] = 1;
                else if (prim == Prim::Edge) out[size_t(m.edge_handle(h).idx())] = 1;
                else out[size_t(h.idx())] = 1;
            }
        }
        return out;
    }
    static std::vector<int64_t> from_face_region(const Mesh& m, const std::vector<uint8_t>& fin, Prim prim) {
        return nonzero(face_to(m, fin, prim));
    }

    static std::vector<uint8_t> edge_to(const Mesh& m, const std::vector<uint8_t>& ein, Prim prim) {
        if (prim == Prim::Edge) return ein;
        std::vector<uint8_t> out;
        if (prim == Prim::Vertex) {
            out.assign(m.n_vertices(), 0);
            for (auto e : m.edges())
                if (ein[size_t(e.idx())]) {
                    HalfedgeHandle h = m.halfedge_handle(e, 0);
                    out[size_t(m.from_vertex_handle(h).idx())] = out[size_t(m.to_vertex_handle(h).idx())] = 1;
                }
        } else if (prim == Prim::Halfedge) {
            out.assign(m.n_halfedges(), 0);
            for (size_t e = 0; e < ein.size(); ++e) out[2 * e] = out[2 * e + 1] = ein[e];
        } else {
            out.assign(m.n_faces(), 0);
            for (auto f : m.faces()) {
                bool all = true;
                for (auto h : m.fh_range(f)) all = all && ein[size_t(m.edge_handle(h).idx())];
                out[size_t(f.idx())] = all;
            }
        }
        return out;
    }

    static std::vector<uint8_t> copy_mask(std::span<uint8_t> s) { return {s.begin(), s.end()}; }

    // -- operations -----------------------------------------------------------
    // A region mask of `prim` grown by one ring (through shared vertices).
    std::vector<uint8_t> grown(Obj& o, Prim prim, const std::vector<uint8_t>& cur) const {
        const Mesh& m = o.mesh();
        std::vector<uint8_t> out = cur;
        if (prim == Prim::Vertex) {
            for (auto v : m.vertices())
                if (cur[size_t(v.idx())])
                    for (auto w : m.vv_range(v)) out[size_t(w.idx())] = 1;
        } else if (prim == Prim::Face) {
            std::vector<uint8_t> vin = face_to(m, cur, Prim::Vertex);
            for (auto v : m.vertices())
                if (vin[size_t(v.idx())])
                    for (auto f : m.vf_range(v)) out[size_t(f.idx())] = 1;
        } else if (prim == Prim::Edge) {
            std::vector<uint8_t> vin = edge_to(m, cur, Prim::Vertex);
            for (auto v : m.vertices())
                if (vin[size_t(v.idx())])
                    for (auto h : m.voh_range(v)) out[size_t(m.edge_handle(h).idx())] = 1;
        } else {
            throw InvalidInput("halfedge selections cannot grow or shrink (convert them to edges first)");
        }
        return out;
    }

    void grow(DataObject& obj, const std::string& primitive) const override {
        Obj& o = cast(obj);
        Prim prim = parse_prim(primitive);
        auto mk = mask(obj, primitive);
        auto out = grown(o, prim, copy_mask(mk));
        std::copy(out.begin(), out.end(), mk.begin());
        announce(obj);
    }

    void shrink(DataObject& obj, const std::string& primitive) const override {
        Obj& o = cast(obj);
        Prim prim = parse_prim(primitive);
        auto mk = mask(obj, primitive);
        std::vector<uint8_t> comp(mk.size());
        for (size_t i = 0; i < mk.size(); ++i) comp[i] = !mk[i];
        auto g = grown(o, prim, comp);  // shrink = not grow(not S)
        for (size_t i = 0; i < mk.size(); ++i) mk[i] = !g[i];
        announce(obj);
    }

    void convert(DataObject& obj, const std::string& from, const std::string& to) const override {
        Obj& o = cast(obj);
        const Mesh& m = o.mesh();
        Prim pf = parse_prim(from), pt = parse_prim(to);
        if (pf == pt) return;
        auto src = copy_mask(mask(obj, from));
        if (pf == Prim::Halfedge) {  // a halfedge selects its edge
            std::vector<uint8_t> e(m.n_edges(), 0);
            for (size_t h = 0; h < src.size(); ++h)
                if (src[h]) e[h / 2] = 1;
            src = std::move(e);
            pf = Prim::Edge;
        }
        std::vector<uint8_t> out = pf == Prim::Vertex ? vertex_to(m, src, pt)
                                 : pf == Prim::Edge ? edge_to(m, src, pt)
                                                    : face_to(m, src, pt);
        if (pf == Prim::Edge && pt == Prim::Edge) out = src;
        auto dst = mask(obj, to);
        std::copy(out.begin(), out.end(), dst.begin());
        announce(obj);
    }

    UpdateType delete_selected(DataObject& obj, const std::string& primitive) const override {
        Obj& o = cast(obj);
        Mesh& m = o.mesh();
        Prim prim = parse_prim(primitive);
        auto sel = copy_mask(mask(obj, primitive));
        size_t count = 0;
        switch (prim) {
            case Prim::Vertex:
                for (size_t i = 0; i < sel.size(); ++i)
                    if (sel[i]) m.delete_vertex(VertexHandle(int(i)), true), ++count;
                break;
            case Prim::Edge:
                for (size_t i = 0; i < sel.size(); ++i)
                    if (sel[i]) m.delete_edge(EdgeHandle(int(i)), true), ++count;
                break;
            case Prim::Face:
                for (size_t i = 0; i < sel.size(); ++i)
                    if (sel[i]) m.delete_face(FaceHandle(int(i)), true), ++count;
                break;
            case Prim::Halfedge:
                throw InvalidInput("selected halfedges cannot be deleted (delete their edges)");
        }
        if (count == 0) return UpdateType::None;
        m.garbage_collection();
        return UpdateType::Geometry | UpdateType::Topology | UpdateType::Selection;
    }

    std::unique_ptr<DataObject> extract(const DataObject& obj, const std::string& primitive) const override {
        const Obj& o = cast(obj);
        Prim prim = parse_prim(primitive);
        const Mesh& m = o.mesh();
        auto& mo = const_cast<Obj&>(o);
        auto sel = copy_mask(mask(mo, primitive));
        std::vector<uint8_t> faces;
        if (prim == Prim::Vertex) faces = vertex_to(m, sel, Prim::Face);
        else if (prim == Prim::Edge) faces = edge_to(m, sel, Prim::Face);
        else if (prim == Prim::Face) faces = sel;
        else throw InvalidInput("new objects need a vertex, edge or face selection, not halfedges");
        auto copy = o.clone();
        Mesh& cm = static_cast<Obj&>(*copy).mesh();
        for (size_t f = 0; f < faces.size(); ++f)
            if (!faces[f]) cm.delete_face(FaceHandle(int(f)), true);
        // Vertices without faces that were not selected vertices go too.
        for (auto v : cm.vertices())
            if (!cm.status(v).deleted() && cm.is_isolated(v) && !(prim == Prim::Vertex && sel[size_t(v.idx())]))
                cm.delete_vertex(v, false);
        cm.garbage_collection();
        copy->set_name(obj.name() + " (selection)");
        return copy;
    }

private:
    static void announce(DataObject& obj) {
        if (obj.scene()) obj.scene()->updated(obj.id(), UpdateType::Selection);
    }
};

}  // namespace

std::shared_ptr<const Selector> triangle_mesh_selector() { return std::make_shared<MeshSelector<TriangleMeshObject>>(); }
std::shared_ptr<const Selector> poly_mesh_selector() { return std::make_shared<MeshSelector<PolyMeshObject>>(); }

}  // namespace of::sel

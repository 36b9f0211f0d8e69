#pragma once
// ModQuadricPlacementT: an OpenMesh decimater module with ModQuadricT's
// area-weighted plane quadrics (Garland & Heckbert 1997) that also chooses
// where the remaining vertex goes: the point minimising the summed quadric
// (the error the priority reports there). HeapDecimaterT and
// SweepDecimaterT ask placement() before a candidate's priority and
// legality and move v1 after collapsing.
// Boundary, locked and feature vertices stay where they are (the halfedge
// collapse of ModQuadricT), so boundaries and locks keep their geometry.
// With any other engine ci.p1 is v1's position: ModQuadricT's priority.
#include <OpenMesh/Core/Geometry/QuadricT.hh>
#include <OpenMesh/Tools/Decimater/ModBaseT.hh>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

namespace of::decimation {

template <class MeshT>
class ModQuadricPlacementT : public OpenMesh::Decimater::ModBaseT<MeshT> {
public:
    DECIMATING_MODULE(ModQuadricPlacementT, MeshT, QuadricPlacement);
    using Quadric = OpenMesh::Geometry::Quadricd;
    using Point = typename Mesh::Point;

    explicit ModQuadricPlacementT(Mesh& mesh) : Base(mesh, false), m_(mesh) {}

    // Largest quadric error allowed (a squared distance); off by default.
    void set_max_err(double e) { max_err_ = e; }

    // Whether a face's plane counts by its area (ModQuadricT's weights, the
    // default) or once (Garland & Heckbert's plain sum of squared distances:
    // finely tessellated parts do not look cheaper to remove), with the
    // boundary planes of add_boundary_planes().
    void set_area_weighted(bool on) { area_weighted_ = on; }

    void initialize() override {
        const Mesh& m = m_;
        q_.assign(m.n_vertices(), Quadric());
        // Fixed vertices stay put. Collapses never put an inner vertex on the
        // boundary, so the flags hold for the whole run.
        fixed_.assign(m.n_vertices(), 0);
        for (auto v : m.vertices()) {
            const auto s = m.status(v);
            fixed_[v.idx()] = s.locked() || s.feature() || m.is_boundary(v);
        }
        for (auto f : m.faces()) {
            auto h = m.halfedge_handle(f);
            const auto a = m.to_vertex_handle(h), b = m.to_vertex_handle(m.next_halfedge_handle(h)),
                       c = m.from_vertex_handle(h);
            const OpenMesh::Vec3d pa(m.point(a)), pb(m.point(b)), pc(m.point(c));
            OpenMesh::Vec3d n = (pb - pa) % (pc - pa);
            double area = n.norm();
            if (area > FLT_MIN) n /= area, area *= 0.5;
            Quadric q(n[0], n[1], n[2], -(pa | n));
            if (area_weighted_) q *= area;
            q_[a.idx()] += q, q_[b.idx()] += q, q_[c.idx()] += q;
        }
        if (!area_weighted_) add_boundary_planes();
    }

    float collapse_priority(const CollapseInfo& ci) override {
        double err;
        if (ci.v0 == last_v0_ && ci.v1 == last_v1_ && ci.p1 == last_p_) {
            err = last_err_;  // placement() just evaluated it
        } else {
            Quadric q = q_[ci.v0.idx()];
            q += q_[ci.v1.idx()];
            err = q(ci.p1);
        }
        return err < max_err_ ? float(err) : float(Base::ILLEGAL_COLLAPSE);
    }

    void postprocess_collapse(const CollapseInfo& ci) override {
        q_[ci.v1.idx()] += q_[ci.v0.idx()];
        last_v0_.invalidate();  // the kept error used the old quadric
    }

    // Whether v stays where it is (boundary, locked or feature vertex).
    bool fixed(typename Mesh::VertexHandle v) const { return fixed_[v.idx()]; }

    // Where v1 goes when v0v1 collapses (its quadric error is kept for the
    // collapse_priority() call that follows).
    Point placement(const CollapseInfo& ci) const {
        Quadric q = q_[ci.v0.idx()];
        q += q_[ci.v1.idx()];
        const Point x = solve(ci, q);
        last_v0_ = ci.v0, last_v1_ = ci.v1, last_p_ = x, last_err_ = q(x);
        return x;
    }

    // The priority of collapsing v0 into v1 (its quadric error, or
    // ILLEGAL_COLLAPSE above max_err) with v1's new place in x: placement()
    // and collapse_priority() in one call, without a CollapseInfo and
    // without the kept state, so safe to call from several threads.
    float priority(typename Mesh::VertexHandle v0, typename Mesh::VertexHandle v1, Point& x) const {
        Quadric q = q_[v0.idx()];
        q += q_[v1.idx()];
        const Point& p1 = m_.point(v1);
        x = fixed_[v0.idx()] || fixed_[v1.idx()] ? p1 : solve(m_.point(v0), p1, q);
        const double err = q(x);
        return err < max_err_ ? float(err) : float(Base::ILLEGAL_COLLAPSE);
    }

private:
    // Garland & Heckbert's boundary constraint: for each boundary edge the
    // plane through it perpendicular to its face, once, on both ends. Face
    // planes alone do not see a collapse along a curved boundary (the kept
    // vertex lies on them), so boundaries would cut their corners.
    void add_boundary_planes() {
        const Mesh& m = m_;
        for (auto h : m.halfedges()) {
            if (!m.is_boundary(h) || m.status(m.edge_handle(h)).deleted()) continue;
            const auto f = m.face_handle(m.opposite_halfedge_handle(h));
            const auto a = m.from_vertex_handle(h), b = m.to_vertex_handle(h);
            const OpenMesh::Vec3d pa(m.point(a)), pb(m.point(b));
            const auto fh = m.halfedge_handle(f);
            const OpenMesh::Vec3d p0(m.point(m.from_vertex_handle(fh))), p1(m.point(m.to_vertex_handle(fh))),
                p2(m.point(m.to_vertex_handle(m.next_halfedge_handle(fh))));
            OpenMesh::Vec3d n = (pb - pa) % ((p1 - p0) % (p2 - p0));
            const double len = n.norm();
            if (len <= DBL_MIN) continue;
            n /= len;
            const Quadric q(n[0], n[1], n[2], -(pa | n));
            q_[a.idx()] += q, q_[b.idx()] += q;
        }
    }

    Point solve(const CollapseInfo& ci, const Quadric& q) const {
        if (fixed_[ci.v0.idx()] || fixed_[ci.v1.idx()]) return ci.p1;
        return solve(ci.p0, ci.p1, q);
    }
    // The point of least q(x) for the collapse of the edge p0 p1.
    Point solve(const Point& p0, const Point& p1, const Quadric& q) const {
        // Solve A x = -b for the symmetric 3x3 part A by Cramer's rule.
        const double a = q.xx(), b = q.xy(), c = q.xz(), e = q.yy(), f = q.yz(), h = q.zz();
        const double c00 = e * h - f * f, c01 = c * f - b * h, c02 = b * f - c * e;
        const double det = a * c00 + b * c01 + c * c02;
        const double scale = std::abs(a) + std::abs(e) + std::abs(h);
        if (std::abs(det) > 1e-10 * scale * scale * scale) {
            const double c11 = a * h - c * c, c12 = b * c - a * f, c22 = a * e - b * b;
            const double rx = -q.xw(), ry = -q.yw(), rz = -q.zw();
            const Point x((c00 * rx + c01 * ry + c02 * rz) / det, (c01 * rx + c11 * ry + c12 * rz) / det,
                          (c02 * rx + c12 * ry + c22 * rz) / det);
            // A nearly flat neighbourhood can put the minimum far off: keep
            // it within the edge's reach.
            const Point mid = 0.5 * (p0 + p1);
            if ((x - mid).sqrnorm() <= (p1 - p0).sqrnorm()) return x;
        }
        // Singular (flat or along a crease): the best of the ends and the middle.
        Point best = p1;
        double err = q(p1);
        for (const Point& p : {p0, Point(0.5 * (p0 + p1))})
            if (const double e2 = q(p); e2 < err) err = e2, best = p;
        return best;
    }

    const Mesh& m_;
    std::vector<Quadric> q_;
    std::vector<uint8_t> fixed_;
    mutable typename Mesh::VertexHandle last_v0_, last_v1_;
    mutable Point last_p_;
    mutable double last_err_ = 0;
    double max_err_ = DBL_MAX;
    bool area_weighted_ = true;
};

}  // namespace of::decimation

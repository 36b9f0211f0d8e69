#pragma once
// CollapseTests: the legality test of a halfedge collapse shared by our
// decimation engines: BaseDecimaterT::is_collapse_legal with
// TriConnectivity::is_collapse_ok inlined (Debian's libOpenMeshCore runs
// the latter with assertions on: see fast_decimater.h), plus, when the
// remaining vertex moves (optimal placement), a flip test over both
// one-rings.
#include <OpenMesh/Tools/Decimater/CollapseInfoT.hh>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "mod_quadric_placement.h"

namespace of::decimation {

template <class Mesh>
class CollapseTests {
    using CollapseInfo = OpenMesh::Decimater::CollapseInfoT<Mesh>;
    using VH = typename Mesh::VertexHandle;
    using HH = typename Mesh::HalfedgeHandle;

public:
    explicit CollapseTests(Mesh& mesh) : mesh_(mesh) {}

    // Optimal placement: v1 moves where `p` says; flips: then forbid
    // collapses that turn a face around v0 or v1 by 90 degrees or more, or
    // make it degenerate (ModNormalFlipping's test, which only looks at v0's
    // faces, as v1 stays put there).
    void set_placement(const ModQuadricPlacementT<Mesh>* p, bool flips) { placement_ = p, check_flips_ = flips; }
    // The flip test takes a face's current normal from its points instead
    // of mesh.normal() (for an engine that does not keep normals up to date).
    void set_normals_from_points(bool on) { normals_from_points_ = on; }
    bool moves() const { return placement_ != nullptr; }

    // The collapse of h, with p1 where v1 would go.
    CollapseInfo info(HH h) const {
        CollapseInfo ci(mesh_, h);
        if (placement_) ci.p1 = placement_->placement(ci);
        return ci;
    }

private:
    bool is_boundary_he(HH h) const { return !mesh_.face_handle(h).is_valid(); }

    // Whether moving v0 and v1 to ci.p1 turns a remaining face around them
    // by 90 degrees or more (against its current normal) or flattens it.
    bool flips(const CollapseInfo& ci) const {
        for (VH u : {ci.v0, ci.v1})
            for (auto h : mesh_.voh_range(u)) {
                const auto f = mesh_.face_handle(h);
                if (!f.is_valid() || f == ci.fl || f == ci.fr) continue;
                const auto& a = mesh_.point(mesh_.to_vertex_handle(h));
                const auto& b = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)));
                const auto n = normals_from_points_ ? (a - mesh_.point(u)) % (b - mesh_.point(u)) : mesh_.normal(f);
                if ((((a - ci.p1) % (b - ci.p1)) | n) <= 0) return true;
            }
        return false;
    }

public:
    // BaseDecimaterT::is_collapse_legal with TriConnectivity::is_collapse_ok
    // inlined: the collapse keeps a manifold mesh and respects locks and
    // feature vertices.
    bool legal(const CollapseInfo& ci) const {
        const Mesh& m = mesh_;
        if (m.status(ci.v0).locked()) return false;
        if (m.status(m.edge_handle(ci.v0v1)).deleted() || m.status(ci.v0).deleted() || m.status(ci.v1).deleted())
            return false;
        // A triangle beside the edge whose two other edges are both boundary.
        if (ci.fl.is_valid() && is_boundary_he(ci.vlv1) && is_boundary_he(ci.v0vl)) return false;
        if (ci.fr.is_valid() && is_boundary_he(ci.vrv0) && is_boundary_he(ci.v1vr)) return false;
        if (ci.vl == ci.vr) return false;  // equal, or both missing (a dangling edge)
        // Link condition: v0 and v1 share no neighbour but vl and vr.
        // (v1's neighbours tagged, then v0's looked up: linear, not quadratic.)
        if (tag_.size() < m.n_vertices()) tag_.assign(m.n_vertices(), 0), stamp_ = 0;
        // cppcheck-suppress knownConditionTrueFalse ; true once the 32-bit stamp wraps
        if (++stamp_ == 0) std::fill(tag_.begin(), tag_.end(), 0), stamp_ = 1;
        for (auto w : m.vv_range(ci.v1)) tag_[w.idx()] = stamp_;
        for (auto w : m.vv_range(ci.v0))
            if (tag_[w.idx()] == stamp_ && w != ci.vl && w != ci.vr) return false;
        const bool b0 = m.is_boundary(ci.v0), b1 = m.is_boundary(ci.v1);
        if (b0 && b1 && !is_boundary_he(ci.v0v1) && !is_boundary_he(ci.v1v0)) return false;
        // A tetrahedron's last two faces: vl and vr joined, both of valence 3.
        if (ci.vl.is_valid() && ci.vr.is_valid() && valence_is_3(ci.vl) && valence_is_3(ci.vr) &&
            joined(ci.vl, ci.vr))
            return false;
        if (m.status(ci.v0).feature() && !m.status(m.edge_handle(ci.v0v1)).feature()) return false;
        if (b0) {
            if (!b1) return false;                                    // boundary vertex into an inner one
            if (ci.vl.is_valid() && ci.vr.is_valid()) return false;  // one one-ring intersection only
        }
        // At least two faces at v0.
        if (m.cw_rotated_halfedge_handle(m.cw_rotated_halfedge_handle(ci.v0v1)) == ci.v0v1) return false;
        return !(placement_ && check_flips_ && flips(ci));
    }

private:
    // (Stops after the fourth neighbour: most vertices have six.)
    bool valence_is_3(VH v) const {
        const HH start = mesh_.halfedge_handle(v);
        HH h = start;
        for (int n = 1; n <= 4; ++n) {
            h = mesh_.cw_rotated_halfedge_handle(h);
            if (h == start) return n == 3;
        }
        return false;
    }
    bool joined(VH a, VH b) const {
        for (auto w : mesh_.vv_range(a))
            if (w == b) return true;
        return false;
    }

    Mesh& mesh_;
    mutable std::vector<uint32_t> tag_;  // per vertex: stamp_ when a neighbour of v1
    mutable uint32_t stamp_ = 0;
    const ModQuadricPlacementT<Mesh>* placement_ = nullptr;
    bool check_flips_ = false;
    bool normals_from_points_ = false;
};

}  // namespace of::decimation

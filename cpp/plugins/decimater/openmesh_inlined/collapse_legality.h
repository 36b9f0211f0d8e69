#pragma once
// CollapseLegality: OpenMesh's BaseDecimaterT::is_collapse_legal with
// TriConnectivity::is_collapse_ok inlined: the collapse keeps a manifold
// mesh and respects locks and feature vertices. Same answers (tests_py
// test_algorithms: method="heap" makes the collapses of OpenMesh's
// DecimaterT, bit for bit).
//
// This folder holds the copies of OpenMesh internals, and only those a
// benchmark shows to pay: Debian's libOpenMeshCore is compiled with
// assertions on, where every status() access compares property type names
// as freshly built strings and the out-of-line calls cannot be inlined.
// bench/decimater_inlined_bench.cpp times each copy against OpenMesh's own
// function on the same mesh and sequence, and bench/bench_algorithms.py
// the heap engine (which uses this test) against OpenMesh's DecimaterT.
#include <OpenMesh/Tools/Decimater/CollapseInfoT.hh>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace of::decimation {

template <class Mesh>
class CollapseLegality {
    using CollapseInfo = OpenMesh::Decimater::CollapseInfoT<Mesh>;
    using VH = typename Mesh::VertexHandle;
    using HH = typename Mesh::HalfedgeHandle;

public:
    explicit CollapseLegality(const Mesh& mesh) : mesh_(mesh) {}

    bool operator()(const CollapseInfo& ci) const {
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
        return m.cw_rotated_halfedge_handle(m.cw_rotated_halfedge_handle(ci.v0v1)) != ci.v0v1;
    }

private:
    bool is_boundary_he(HH h) const { return !mesh_.face_handle(h).is_valid(); }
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

    const Mesh& mesh_;
    mutable std::vector<uint32_t> tag_;  // per vertex: stamp_ when a neighbour of v1
    mutable uint32_t stamp_ = 0;
};

}  // namespace of::decimation

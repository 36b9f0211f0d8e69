#pragma once
// FastDecimaterT: the algorithm of OpenMesh's DecimaterT (a heap of
// vertices, each keyed by its cheapest legal outgoing halfedge collapse, the
// one-ring re-keyed after every collapse) on OpenMesh's BaseDecimaterT, so
// every OpenMesh module, the observer and mesh.collapse() work unchanged.
//
// Why not DecimaterT itself: its legality test calls
// TriConnectivity::is_collapse_ok, compiled into Debian's libOpenMeshCore
// with assertions on, where every status() access compares property type
// names as freshly built strings. On 1.07M -> 100k faces that test took 54%
// of the run (memcmp 13%, malloc/free 8%; perf). The same tests inlined here
// give the same collapses in the same order (tests_py compares the results).
//
// With set_placement() the remaining vertex moves to the point its quadric
// module chooses (ModQuadricPlacementT), so candidates are evaluated there,
// both one-rings are checked for flips and the whole new one-ring of v1 is
// re-keyed after a collapse.
#include <OpenMesh/Tools/Decimater/BaseDecimaterT.hh>
#include <OpenMesh/Tools/Utils/HeapT.hh>
#include <algorithm>
#include <cfloat>
#include <vector>

#include "mod_quadric_placement.h"

namespace of::decimation {

template <class Mesh>
class FastDecimaterT : public OpenMesh::Decimater::BaseDecimaterT<Mesh> {
    using Base = OpenMesh::Decimater::BaseDecimaterT<Mesh>;
    using CollapseInfo = typename Base::CollapseInfo;
    using VH = typename Mesh::VertexHandle;
    using HH = typename Mesh::HalfedgeHandle;

public:
    explicit FastDecimaterT(Mesh& mesh) : Base(mesh), mesh_(mesh) {}

    // Optimal placement: v1 moves where `p` says (p must be this
    // decimater's priority module and the only one); flips: then forbid
    // collapses that turn a face around v0 or v1 by 90 degrees or more, or
    // make it degenerate (ModNormalFlipping's test, which only looks at v0's
    // faces, as v1 stays put there).
    void set_placement(const ModQuadricPlacementT<Mesh>* p, bool flips) { placement_ = p, check_flips_ = flips; }

    // Collapses until at most nv vertices or nf faces remain, or nothing is
    // legal, or the observer aborts. Returns the number of collapses.
    size_t decimate_to_faces(size_t nv, size_t nf) {
        if (!this->is_initialized() || nv >= mesh_.n_vertices() || nf >= mesh_.n_faces()) return 0;
        return run(nv, nf, SIZE_MAX);
    }
    size_t decimate_to(size_t nv) {
        if (!this->is_initialized() || nv >= mesh_.n_vertices()) return 0;
        return run(nv, 0, SIZE_MAX);
    }
    // Up to n collapses (0: as many as are legal).
    size_t decimate(size_t n) {
        if (!this->is_initialized()) return 0;
        return run(0, 0, n ? n : SIZE_MAX);
    }

private:
    struct HeapInterface {
        FastDecimaterT* d;
        bool less(VH a, VH b) const { return d->prio_[a.idx()] < d->prio_[b.idx()]; }
        bool greater(VH a, VH b) const { return d->prio_[a.idx()] > d->prio_[b.idx()]; }
        int get_heap_position(VH v) const { return d->pos_[v.idx()]; }
        void set_heap_position(VH v, int p) { d->pos_[v.idx()] = p; }
    };
    using Heap = OpenMesh::Utils::HeapT<VH, HeapInterface>;

    size_t run(size_t nv_target, size_t nf_target, size_t max_collapses) {
        const size_t n = mesh_.n_vertices();
        prio_.assign(n, -1.f);
        pos_.assign(n, -1);
        target_.assign(n, HH());
        Heap heap(HeapInterface{this});
        heap_ = &heap;
        heap.reserve(n);
        for (auto v : mesh_.vertices())
            if (!mesh_.status(v).deleted()) key_vertex(v);

        size_t nv = mesh_.n_vertices(), nf = mesh_.n_faces(), collapses = 0;
        const bool update_normals = mesh_.has_face_normals();
        std::vector<VH> support;
        while (!heap.empty() && nv > nv_target && nf > nf_target && collapses < max_collapses) {
            const VH vp = heap.front();
            const HH v0v1 = target_[vp.idx()];
            heap.pop_front();
            CollapseInfo ci = info(v0v1);
            if (!legal(ci)) continue;
            support.clear();
            for (auto w : mesh_.vv_range(ci.v0)) support.push_back(w);
            ++collapses, --nv;
            nf -= (mesh_.is_boundary(ci.v0v1) || mesh_.is_boundary(ci.v1v0)) ? 1 : 2;
            this->preprocess_collapse(ci);
            mesh_.collapse(v0v1);
            if (placement_) {
                // v1 moved: every neighbour's collapses towards it changed.
                mesh_.set_point(ci.v1, ci.p1);
                support.clear();
                support.push_back(ci.v1);
                for (auto w : mesh_.vv_range(ci.v1)) support.push_back(w);
            }
            if (update_normals)
                for (auto f : mesh_.vf_range(ci.v1))
                    if (!mesh_.status(f).deleted()) mesh_.set_normal(f, mesh_.calc_face_normal(f));
            this->postprocess_collapse(ci);
            for (VH w : support) key_vertex(w);
            if (!this->notify_observer(collapses)) break;
        }
        heap_ = nullptr;
        return collapses;
    }

    // DecimaterT::heap_vertex: v's cheapest legal outgoing collapse (the
    // first in circulation order among equals). Priorities come first, then
    // legality in ascending priority until one passes: the same choice with
    // one test per vertex instead of one per running minimum (modules'
    // priorities do not change the mesh).
    void key_vertex(VH v) {
        float best = FLT_MAX;
        HH target;
        if (!mesh_.status(v).locked()) {
            cand_.clear();
            for (auto h : mesh_.voh_range(v)) {
                CollapseInfo ci = info(h);
                const float p = this->collapse_priority(ci);
                if (p >= 0.f && p < FLT_MAX) cand_.push_back({p, h, ci.p1});
            }
            std::stable_sort(cand_.begin(), cand_.end(), [](const auto& a, const auto& b) { return a.prio < b.prio; });
            for (const Candidate& c : cand_) {
                CollapseInfo ci(mesh_, c.h);
                ci.p1 = c.p1;
                if (legal(ci)) {
                    best = c.prio, target = c.h;
                    break;
                }
            }
        }
        target_[v.idx()] = target;
        if (target.is_valid()) {
            prio_[v.idx()] = best;
            if (heap_->is_stored(v)) heap_->update(v);
            else heap_->insert(v);
        } else {
            if (heap_->is_stored(v)) heap_->remove(v);
            prio_[v.idx()] = -1.f;
        }
    }

    bool is_boundary_he(HH h) const { return !mesh_.face_handle(h).is_valid(); }

    // The collapse of h, with p1 where v1 would go.
    CollapseInfo info(HH h) {
        CollapseInfo ci(mesh_, h);
        if (placement_) ci.p1 = placement_->placement(ci);
        return ci;
    }

    // Whether moving v0 and v1 to ci.p1 turns a remaining face around them
    // by 90 degrees or more (against its current normal) or flattens it.
    bool flips(const CollapseInfo& ci) const {
        for (VH u : {ci.v0, ci.v1})
            for (auto h : mesh_.voh_range(u)) {
                const auto f = mesh_.face_handle(h);
                if (!f.is_valid() || f == ci.fl || f == ci.fr) continue;
                const auto& a = mesh_.point(mesh_.to_vertex_handle(h));
                const auto& b = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)));
                if ((((a - ci.p1) % (b - ci.p1)) | mesh_.normal(f)) <= 0) return true;
            }
        return false;
    }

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
        ring_.clear();
        for (auto w : m.vv_range(ci.v1))
            if (w != ci.vl && w != ci.vr) ring_.push_back(w);
        for (auto w : m.vv_range(ci.v0))
            if (w != ci.vl && w != ci.vr)
                for (VH r : ring_)
                    if (r == w) return false;
        const bool b0 = m.is_boundary(ci.v0), b1 = m.is_boundary(ci.v1);
        if (b0 && b1 && !is_boundary_he(ci.v0v1) && !is_boundary_he(ci.v1v0)) return false;
        // A tetrahedron's last two faces: vl and vr joined, both of valence 3.
        if (ci.vl.is_valid() && ci.vr.is_valid() && valence(ci.vl) == 3 && valence(ci.vr) == 3 &&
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

    size_t valence(VH v) const {
        size_t n = 0;
        for (auto h : mesh_.voh_range(v)) (void)h, ++n;
        return n;
    }
    bool joined(VH a, VH b) const {
        for (auto w : mesh_.vv_range(a))
            if (w == b) return true;
        return false;
    }

    Mesh& mesh_;
    std::vector<float> prio_;
    std::vector<int> pos_;
    std::vector<HH> target_;
    Heap* heap_ = nullptr;
    mutable std::vector<VH> ring_;
    struct Candidate {
        float prio;
        HH h;
        typename Mesh::Point p1;
    };
    std::vector<Candidate> cand_;
    const ModQuadricPlacementT<Mesh>* placement_ = nullptr;
    bool check_flips_ = false;
};

}  // namespace of::decimation

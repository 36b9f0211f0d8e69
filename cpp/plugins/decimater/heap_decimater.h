#pragma once
// HeapDecimaterT (method="heap", the default): the algorithm of OpenMesh's
// DecimaterT (a heap of vertices, each keyed by its cheapest legal outgoing
// halfedge collapse, the one-ring re-keyed after every collapse) on
// OpenMesh's BaseDecimaterT, so every OpenMesh module, the observer and
// mesh.collapse() work unchanged. With placement="vertex" it makes
// DecimaterT's collapses in DecimaterT's order (tests_py compares the
// results bit for bit), faster: its legality test is the inlined one
// (openmesh_inlined/collapse_legality.h).
//
// What DecimaterT cannot do: with set_placement() the remaining vertex
// moves to the point its quadric module chooses (ModQuadricPlacementT), so
// candidates are evaluated there, both one-rings are checked for flips and
// the whole new one-ring of v1 is re-keyed after a collapse. That is the
// most accurate method (bench/bench_algorithms.py).
#include <OpenMesh/Tools/Decimater/BaseDecimaterT.hh>
#include <OpenMesh/Tools/Utils/HeapT.hh>
#include <algorithm>
#include <cfloat>
#include <vector>

#include "collapse_tests.h"

namespace of::decimation {

template <class Mesh>
class HeapDecimaterT : public OpenMesh::Decimater::BaseDecimaterT<Mesh> {
    using Base = OpenMesh::Decimater::BaseDecimaterT<Mesh>;
    using CollapseInfo = typename Base::CollapseInfo;
    using VH = typename Mesh::VertexHandle;
    using HH = typename Mesh::HalfedgeHandle;

public:
    explicit HeapDecimaterT(Mesh& mesh) : Base(mesh), mesh_(mesh), tests_(mesh) {}

    // Optimal placement: v1 moves where `p` says (p must be this
    // decimater's priority module and the only one); see CollapseTests.
    void set_placement(const ModQuadricPlacementT<Mesh>* p, bool flips) { tests_.set_placement(p, flips); }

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
        HeapDecimaterT* d;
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
            CollapseInfo ci = tests_.info(v0v1);
            if (!tests_.legal(ci)) continue;
            support.clear();
            for (auto w : mesh_.vv_range(ci.v0)) support.push_back(w);
            ++collapses, --nv;
            nf -= (mesh_.is_boundary(ci.v0v1) || mesh_.is_boundary(ci.v1v0)) ? 1 : 2;
            this->preprocess_collapse(ci);
            mesh_.collapse(v0v1);
            if (tests_.moves()) {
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
                CollapseInfo ci = tests_.info(h);
                const float p = this->collapse_priority(ci);
                if (p >= 0.f && p < FLT_MAX) cand_.push_back({p, h, ci.p1});
            }
            std::stable_sort(cand_.begin(), cand_.end(), [](const auto& a, const auto& b) { return a.prio < b.prio; });
            for (const Candidate& c : cand_) {
                CollapseInfo ci(mesh_, c.h);
                ci.p1 = c.p1;
                if (tests_.legal(ci)) {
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

    Mesh& mesh_;
    std::vector<float> prio_;
    std::vector<int> pos_;
    std::vector<HH> target_;
    Heap* heap_ = nullptr;
    CollapseTests<Mesh> tests_;
    struct Candidate {
        float prio;
        HH h;
        typename Mesh::Point p1;
    };
    std::vector<Candidate> cand_;
};

}  // namespace of::decimation

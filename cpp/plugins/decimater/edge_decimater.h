#pragma once
// EdgeDecimaterT: Garland & Heckbert's loop, quadric-optimal edge collapses
// taken from a heap of edges, on OpenMesh's BaseDecimaterT (modules,
// observer) and mesh.collapse().
//
// Why besides FastDecimaterT (DecimaterT's algorithm): after each collapse
// DecimaterT re-keys every neighbour vertex over all its outgoing
// halfedges (~54 candidates with optimal placement) and tests legality
// when keying; on 1.07M -> 100k faces that evaluation took ~57% of the run
// (legality 17%, placement 16%, flips 12%, keying 8%, heap 4%; perf).
// Here an edge is evaluated once when its quadrics change (~8 per
// collapse), legality only when it reaches the top; a popped edge that is
// not legal waits until a collapse beside it re-evaluates it (the plugin
// runs another round if the target is not met).
#include <OpenMesh/Tools/Decimater/BaseDecimaterT.hh>
#include <cfloat>
#include <vector>

#include "collapse.h"
#include "collapse_tests.h"
#include "edge_heap.h"
#include "openflipper/types/parallel_chunks.h"

namespace of::decimation {

template <class Mesh>
class EdgeDecimaterT : public OpenMesh::Decimater::BaseDecimaterT<Mesh> {
    using Base = OpenMesh::Decimater::BaseDecimaterT<Mesh>;
    using CollapseInfo = typename Base::CollapseInfo;
    using VH = typename Mesh::VertexHandle;
    using HH = typename Mesh::HalfedgeHandle;
    using EH = typename Mesh::EdgeHandle;

public:
    explicit EdgeDecimaterT(Mesh& mesh) : Base(mesh), mesh_(mesh), tests_(mesh) { tests_.set_normals_from_points(true); }

    // p: this decimater's priority module (the only one), which places v1.
    void set_placement(const ModQuadricPlacementT<Mesh>* p, bool flips) { placement_ = p, tests_.set_placement(p, flips); }
    // Face normals are left stale until the run ends (the flip test takes
    // them from the points); callers update them afterwards.

    size_t decimate_to_faces(size_t nv, size_t nf) {
        if (!ready() || nv >= mesh_.n_vertices() || nf >= mesh_.n_faces()) return 0;
        return run(nv, nf, SIZE_MAX);
    }
    size_t decimate_to(size_t nv) {
        if (!ready() || nv >= mesh_.n_vertices()) return 0;
        return run(nv, 0, SIZE_MAX);
    }
    size_t decimate(size_t n) { return ready() ? run(0, 0, n ? n : SIZE_MAX) : 0; }

private:
    bool ready() const { return this->is_initialized() && placement_; }

    // (Re-)evaluates edge e: its cheaper legal-looking direction keys it in
    // the heap (legality proper is tested when it reaches the top). Returns
    // the priority (FLT_MAX: no direction) and sets target_[e].
    float evaluate(EH e) {
        const HH h0 = mesh_.halfedge_handle(e, 0);
        const VH a = mesh_.to_vertex_handle(h0), b = mesh_.from_vertex_handle(h0);
        typename Mesh::Point x;
        // Both ends free (not locked, feature or boundary): both directions
        // give the same point and error.
        if (!placement_->fixed(a) && !placement_->fixed(b)) {
            const float p = placement_->priority(b, a, x);
            target_[e.idx()] = p >= 0.f ? h0 : HH();
            return p >= 0.f ? p : FLT_MAX;
        }
        float best = FLT_MAX;
        HH target;
        for (int i = 0; i < 2; ++i) {
            const HH h = mesh_.halfedge_handle(e, i);
            const VH v0 = mesh_.from_vertex_handle(h), v1 = mesh_.to_vertex_handle(h);
            if (mesh_.status(v0).locked() || (mesh_.is_boundary(v0) && !mesh_.is_boundary(v1))) continue;
            const float p = placement_->priority(v0, v1, x);
            if (p >= 0.f && p < best) best = p, target = h;
        }
        target_[e.idx()] = target;
        return best;
    }
    void push_edge(EH e) {
        const float p = evaluate(e);
        if (p == FLT_MAX) heap_.remove(e.idx());
        else heap_.set(e.idx(), p);
    }

    size_t run(size_t nv_target, size_t nf_target, size_t max_collapses) {
        const size_t ne = mesh_.n_edges();
        target_.assign(ne, HH());
        heap_.reset(ne);
        // The first evaluation of every edge, in parallel (evaluate() writes
        // only target_[e] and reads the quadrics), then the heap in O(n).
        std::vector<float> prio(ne, FLT_MAX);
        of::detail::parallel_chunks(ne, 1 << 14, 4, [&](size_t, size_t b, size_t end) {
            for (size_t i = b; i < end; ++i)
                if (const EH e{int(i)}; !mesh_.status(e).deleted()) prio[i] = evaluate(e);
        });
        for (size_t i = 0; i < ne; ++i)
            if (prio[i] != FLT_MAX) heap_.append(int(i), prio[i]);
        heap_.build();

        size_t nv = mesh_.n_vertices(), nf = mesh_.n_faces(), collapses = 0;
        while (!heap_.empty() && nv > nv_target && nf > nf_target && collapses < max_collapses) {
            const EH e(heap_.top());
            heap_.pop();
            const HH h = target_[e.idx()];
            const CollapseInfo ci = tests_.info(h);
            const size_t removes = (mesh_.is_boundary(ci.v0v1) || mesh_.is_boundary(ci.v1v0)) ? 1 : 2;
            // One face short of the target only a boundary collapse lands on it.
            if (nf < nf_target + removes || !tests_.legal(ci)) continue;
            ++collapses, --nv;
            nf -= removes;
            // The edges that vanish leave the heap.
            for (auto e2 : mesh_.ve_range(ci.v0)) heap_.remove(e2.idx());
            CollapseInfo work = ci;
            this->preprocess_collapse(work);
            collapse_halfedge(mesh_, h);
            mesh_.set_point(ci.v1, ci.p1);
            this->postprocess_collapse(work);
            for (auto e2 : mesh_.ve_range(ci.v1)) push_edge(e2);
            if (!this->notify_observer(collapses)) break;
        }
        heap_.reset(0);
        return collapses;
    }

    Mesh& mesh_;
    CollapseTests<Mesh> tests_;
    const ModQuadricPlacementT<Mesh>* placement_ = nullptr;
    std::vector<HH> target_;
    EdgeHeap heap_;
};

}  // namespace of::decimation

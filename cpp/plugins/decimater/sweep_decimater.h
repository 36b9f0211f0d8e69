#pragma once
// SweepDecimaterT (method="sweeps"): Garland & Heckbert's quadric-optimal
// edge collapses on OpenMesh's BaseDecimaterT (modules, observer) and
// OpenMesh's connectivity, in threshold sweeps (Forstmann's fast quadric
// simplification, which fast-simplification implements): passes over the
// edges in index order, each collapsing every legal edge below a threshold
// that touches no vertex moved in the same pass. Memory order and no heap,
// so faster than the heap (bench/bench_algorithms.py), with a slightly
// larger mean error.
//
// An edge is evaluated once when its quadrics change (~8 per collapse),
// legality only when it is taken (the heap engine keys a vertex by all its
// outgoing halfedges, legality included, after every collapse nearby); an
// edge that is not legal waits for the next pass (the plug-in runs another
// round if the target is not met). Collapses go through
// openmesh_inlined/collapse.h.
#include <OpenMesh/Tools/Decimater/BaseDecimaterT.hh>
#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <vector>

#include "openmesh_inlined/collapse.h"
#include "collapse_tests.h"
#include "openflipper/types/parallel_chunks.h"

namespace of::decimation {

template <class Mesh, class Collapse = InlinedCollapse>
class SweepDecimaterT : public OpenMesh::Decimater::BaseDecimaterT<Mesh> {
    using Base = OpenMesh::Decimater::BaseDecimaterT<Mesh>;
    using CollapseInfo = typename Base::CollapseInfo;
    using VH = typename Mesh::VertexHandle;
    using HH = typename Mesh::HalfedgeHandle;
    using EH = typename Mesh::EdgeHandle;

public:
    explicit SweepDecimaterT(Mesh& mesh) : Base(mesh), mesh_(mesh), tests_(mesh) { tests_.set_normals_from_points(true); }

    // p: this decimater's priority module (the only one), which places v1.
    // Face normals are left stale until the run ends (the flip test takes
    // them from the points); callers update them afterwards.
    void set_placement(const ModQuadricPlacementT<Mesh>* p, bool flips) { placement_ = p, tests_.set_placement(p, flips); }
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

    // (Re-)evaluates edge e: its cheaper legal-looking direction keys it
    // (legality proper is tested when it is taken). Returns the priority
    // (FLT_MAX: no direction) and sets target_[e].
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
    size_t run(size_t nv_target, size_t nf_target, size_t max_collapses) {
        const size_t ne = mesh_.n_edges();
        target_.assign(ne, HH());
        // The first evaluation of every edge, in parallel (evaluate() writes
        // only target_[e] and reads the quadrics).
        std::vector<float> prio(ne, FLT_MAX);
        of::detail::parallel_chunks(ne, 1 << 14, 4, [&](size_t, size_t b, size_t end) {
            for (size_t i = b; i < end; ++i)
                if (const EH e{int(i)}; !mesh_.status(e).deleted()) prio[i] = evaluate(e);
        });
        return run_sweeps(nv_target, nf_target, max_collapses, prio);
    }

    // The collapse of h if it is legal and keeps the face target: collapses,
    // moves v1 and updates the quadrics; the edges at v0 get prio FLT_MAX,
    // the edges at v1 are re-evaluated into prio and marked moved in this
    // pass. Returns the faces removed (0: not collapsed).
    size_t try_collapse(HH h, size_t nf, size_t nf_target, std::vector<float>& prio, uint32_t pass) {
        const CollapseInfo ci = tests_.info(h);
        const size_t removes = (mesh_.is_boundary(ci.v0v1) || mesh_.is_boundary(ci.v1v0)) ? 1 : 2;
        // One face short of the target only a boundary collapse lands on it.
        // Not legal: tried again next pass (a collapse nearby may have made
        // it legal; waiting for the edge's own re-evaluation, as a heap
        // does, gave a larger Hausdorff distance: 1.83e-4 against 1.76e-4).
        if (nf < nf_target + removes || !tests_.legal(ci)) return 0;
        for (auto e2 : mesh_.ve_range(ci.v0)) prio[e2.idx()] = FLT_MAX;
        CollapseInfo work = ci;
        this->preprocess_collapse(work);
        Collapse()(mesh_, h);
        mesh_.set_point(ci.v1, ci.p1);
        this->postprocess_collapse(work);
        for (auto e2 : mesh_.ve_range(ci.v1)) prio[e2.idx()] = evaluate(e2), moved_[e2.idx()] = pass;
        return removes;
    }

    // The threshold of a sweep: the priority below which about `want` of
    // the live edges lie, from a sample of every stride-th edge; FLT_MAX
    // when the sample runs out (take every edge with a priority).
    float threshold(const std::vector<float>& prio, size_t want) {
        const size_t ne = prio.size(), stride = std::max<size_t>(1, ne / 65536);
        sample_.clear();
        for (size_t i = 0; i < ne; i += stride)
            if (prio[i] != FLT_MAX) sample_.push_back(prio[i]);
        if (sample_.empty()) return -1.f;
        const size_t live = sample_.size() * stride;
        const size_t r = (want * sample_.size() + live - 1) / live;
        if (r >= sample_.size()) return FLT_MAX;
        std::nth_element(sample_.begin(), sample_.begin() + std::ptrdiff_t(r), sample_.end());
        return sample_[r];
    }

    size_t run_sweeps(size_t nv_target, size_t nf_target, size_t max_collapses, std::vector<float>& prio) {
        const size_t ne = mesh_.n_edges();
        // Per edge: the pass in which an end of it last moved (the edges at
        // v1 are those re-evaluated after a collapse, so a check of the edge
        // alone, in edge order, instead of both its vertices).
        moved_.assign(ne, 0);
        size_t nv = mesh_.n_vertices(), nf = mesh_.n_faces(), collapses = 0;
        double fraction = kSweepFraction;
        for (uint32_t pass = 1; nv > nv_target && nf > nf_target && collapses < max_collapses; ++pass) {
            const size_t need = std::min({nv - nv_target, (nf - nf_target + 1) / 2, max_collapses - collapses});
            const size_t want = size_t(std::clamp(fraction * double(need), 1.0, double(ne)));
            const float t = threshold(prio, want);
            if (t < 0.f) break;  // no edge has a priority
            size_t done = 0;
            for (size_t i = 0; i < ne && nv > nv_target && nf > nf_target && collapses < max_collapses; ++i) {
                if (prio[i] > t || prio[i] == FLT_MAX || moved_[i] == pass) continue;
                const size_t removes = try_collapse(target_[i], nf, nf_target, prio, pass);
                if (!removes) continue;
                ++collapses, ++done, --nv;
                nf -= removes;
                if (!this->notify_observer(collapses)) return collapses;
            }
            // Few collapses (the ones below the threshold were illegal or
            // blocked): take more next pass; none with every edge taken: done.
            if (done == 0 && t == FLT_MAX) break;
            fraction = 4 * done < want ? 2 * fraction : kSweepFraction;
        }
        return collapses;
    }

    // The share of the collapses still to do that a pass's threshold aims
    // at. bench_algorithms (igea, 1.07M -> 100k faces): 0.4-0.8 give
    // Hausdorff/diag 1.61e-4-1.69e-4 (1.0: 1.77e-4), fewer passes are
    // faster (0.4: 1.63 s, 0.6: 1.52 s); above 0.6 fandisk's mean error
    // grows (0.8: 15x the heap's; tests_py).
    static constexpr double kSweepFraction = 0.6;

    Mesh& mesh_;
    CollapseTests<Mesh> tests_;
    const ModQuadricPlacementT<Mesh>* placement_ = nullptr;
    std::vector<HH> target_;
    std::vector<float> sample_;
    std::vector<uint32_t> moved_;
};

}  // namespace of::decimation

#pragma once
// CollapseTests: the legality test of a halfedge collapse shared by our
// decimation engines (heap_decimater.h, sweep_decimater.h): OpenMesh's
// (openmesh_inlined/collapse_legality.h) plus, when the remaining vertex
// moves (optimal placement), a flip test over both one-rings.
#include <OpenMesh/Tools/Decimater/CollapseInfoT.hh>

#include "mod_quadric_placement.h"
#include "openmesh_inlined/collapse_legality.h"

namespace of::decimation {

template <class Mesh>
class CollapseTests {
    using CollapseInfo = OpenMesh::Decimater::CollapseInfoT<Mesh>;
    using VH = typename Mesh::VertexHandle;
    using HH = typename Mesh::HalfedgeHandle;

public:
    explicit CollapseTests(Mesh& mesh) : mesh_(mesh), legality_(mesh) {}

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

    // The collapse keeps a manifold mesh, respects locks and feature
    // vertices (OpenMesh's test, inlined) and, with optimal placement and
    // flips, turns no face over.
    bool legal(const CollapseInfo& ci) const { return legality_(ci) && !(placement_ && check_flips_ && flips(ci)); }

private:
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

    Mesh& mesh_;
    CollapseLegality<Mesh> legality_;
    const ModQuadricPlacementT<Mesh>* placement_ = nullptr;
    bool check_flips_ = false;
    bool normals_from_points_ = false;
};

}  // namespace of::decimation

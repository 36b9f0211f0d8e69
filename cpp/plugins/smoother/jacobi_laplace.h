#pragma once
// OpenMesh's JacobiLaplaceSmootherT<TriMesh> (C0 and C1), bit for bit, in
// parallel. OpenMesh walks the halfedge structure and its property maps in
// every iteration, on one thread; here each vertex's one-ring (in OpenMesh's
// outgoing-halfedge order), the weights and the active set are gathered
// once (one_ring.h), and an iteration is a parallel pass over the active
// vertices into a second buffer (Jacobi: all read the old positions; the two
// buffers swap roles each iteration). Each vertex runs OpenMesh's operations
// in OpenMesh's order, so the points are those of OpenMesh's smoother to the
// bit. OpenMesh's conventions, kept:
// - active: the selected vertices (all when none is selected status-wise),
//   minus boundary and locked ones; with skip_features also minus feature
//   vertices and those on a feature edge or face; C1: minus the ring next to
//   the boundary;
// - weights: uniform for Tangential and Both, cotangent of the initial
//   positions for Normal, which OpenMesh does NOT project onto the normal;
// - Tangential: the displacement from the initial point is projected onto
//   the initial tangent plane; otherwise a local error tolerance clamps the
//   motion along the initial normal.
#include "openflipper/plugins/smoother/smooth_component.h"
#include "openflipper/types/mesh_traits.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace of::smooth {

class JacobiLaplace {
public:
    using Point = TriMesh::Point;

    // As OpenMesh's SmootherT(mesh); skip_features(skip_features);
    // initialize(component, c1 ? C1 : C0); and, for tolerance >= 0,
    // set_absolute_local_error(tolerance): the motion along the initial
    // normal stays within it (ignored for Tangential, as there). Reads the
    // status flags once, and the initial normals where they are used
    // (Tangential, a tolerance): it leaves the mesh's normals stale, unlike
    // OpenMesh's initialize(); update them after smoothing.
    JacobiLaplace(TriMesh& mesh, Component component, bool c1, bool skip_features, double tolerance = -1.0);

    // n iterations (OpenMesh's smooth(n)); before_each(i), if given, runs
    // before iteration i (progress, cancel) and may throw: the mesh's points
    // then hold the result of iteration i - 1.
    void smooth(unsigned n, const std::function<void(unsigned)>& before_each = {});

private:
    void iterate(const Point* src, Point* dst);
    void copy_active(const Point* src, Point* dst) const;

    TriMesh& mesh_;
    Component component_;
    bool c1_;
    double tolerance_;                         // < 0: no local error check (OpenMesh's default)
    std::vector<int> active_;                  // active vertices, ascending
    std::vector<uint32_t> ring_begin_;         // CSR over all vertices: ring_[ring_begin_[v] .. ring_begin_[v+1])
    std::vector<int> ring_;                    // one-ring in OpenMesh's voh order
    std::vector<double> ring_weight_;          // edge weight per ring entry; empty for uniform (all 1)
    std::vector<double> vertex_weight_;        // 1 / sum of edge weights (0 where the sum is 0)
    std::vector<double> inv_diag_;             // C1, per active vertex: 1 / diag
    std::vector<uint8_t> has_diag_;            // C1, per active vertex: diag != 0
    std::vector<Point> orig_point_, orig_normal_;  // per active vertex, for Tangential or a tolerance
    std::vector<Point> buffer_;                // the other position buffer (the mesh's points are one)
    std::vector<Point> umbrella_;              // C1: per vertex
};

}  // namespace of::smooth

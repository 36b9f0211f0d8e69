#include "openflipper/types/volume/volume_boundary.h"

#include <atomic>
#include <cmath>

#include "openflipper/types/mesh_build.h"
#include "openflipper/types/mesh_vertex_map.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::volume {

using detail::exclusive_scan;
using detail::parallel_for_each;

namespace {

// The boundary half-face of face f, or kNone.
int32_t boundary_side(const Faces& f, size_t face) {
    const int32_t h = int32_t(2 * face);
    if (f.is_boundary_halfface(h)) return h;
    if (f.is_boundary_halfface(h + 1)) return h + 1;
    return kNone;
}

}  // namespace

BoundarySurface extract_boundary(const VolumeMeshObject& vm, bool triangulate) {
    const auto faces = vm.faces();
    const Faces& f = *faces;
    const size_t nf = f.n_faces(), nv = vm.n_vertices();
    IndexArray first;  // per face: boundary faces before it
    const size_t nb = size_t(exclusive_scan(nf, [&](size_t i) { return int64_t(boundary_side(f, i) != kNone); }, first));
    std::vector<int32_t> halffaces(nb);
    parallel_for_each(nf, [&](size_t i) {
        if (const int32_t h = boundary_side(f, i); h != kNone) halffaces[size_t(first[i])] = h;
    });

    std::vector<uint8_t> used(nv, 0);
    parallel_for_each(nb, [&](size_t b) {
        const size_t face = size_t(halffaces[b] >> 1);
        for (int32_t v : f.face(face)) std::atomic_ref<uint8_t>(used[size_t(v)]).store(1, std::memory_order_relaxed);
    });
    IndexArray new_index;
    const size_t n_used = size_t(exclusive_scan(nv, [&](size_t v) { return int64_t(used[v]); }, new_index));

    BoundarySurface s;
    s.vertex_map.resize(n_used);
    s.arrays.points.resize(3 * n_used);
    const double* P = vm.points().data();
    parallel_for_each(nv, [&](size_t v) {
        if (!used[v]) return;
        const size_t i = size_t(new_index[v]);
        s.vertex_map[i] = int32_t(v);
        for (size_t a = 0; a < 3; ++a) s.arrays.points[3 * i + a] = P[3 * v + a];
    });

    // Corners per output face: a k-gon gives k corners, or k - 2 triangles when triangulating.
    const auto pieces = [&](size_t b) { return triangulate ? f.face_size(size_t(halffaces[b] >> 1)) - 2 : size_t(1); };
    const auto piece_corners = [&](size_t b) {
        return triangulate ? 3 * pieces(b) : f.face_size(size_t(halffaces[b] >> 1));
    };
    IndexArray face_start, corner_start;
    const size_t n_out = size_t(exclusive_scan(nb, [&](size_t b) { return int64_t(pieces(b)); }, face_start));
    const size_t n_corners = size_t(exclusive_scan(nb, [&](size_t b) { return int64_t(piece_corners(b)); }, corner_start));
    s.arrays.face_offsets.resize(n_out + 1);
    s.arrays.face_indices.resize(n_corners);
    s.halffaces.resize(n_out);
    parallel_for_each(nb, [&](size_t b) {
        const int32_t h = halffaces[b];
        const size_t n = f.face_size(size_t(h >> 1));
        size_t out_face = size_t(face_start[b]), corner = size_t(corner_start[b]);
        const auto vertex = [&](size_t i) { return uint32_t(new_index[size_t(f.halfface_vertex(h, i))]); };
        if (!triangulate) {
            s.arrays.face_offsets[out_face] = uint32_t(corner);
            s.halffaces[out_face] = h;
            for (size_t i = 0; i < n; ++i) s.arrays.face_indices[corner + i] = vertex(i);
            return;
        }
        for (size_t t = 0; t + 2 < n; ++t, ++out_face, corner += 3) {
            s.arrays.face_offsets[out_face] = uint32_t(corner);
            s.halffaces[out_face] = h;
            s.arrays.face_indices[corner] = vertex(0);
            s.arrays.face_indices[corner + 1] = vertex(t + 1);
            s.arrays.face_indices[corner + 2] = vertex(t + 2);
        }
    });
    s.arrays.face_offsets[n_out] = uint32_t(n_corners);
    return s;
}

std::unique_ptr<DataObject> boundary_mesh(const VolumeMeshObject& vm, bool triangulate) {
    BoundarySurface s = extract_boundary(vm, triangulate);
    std::unique_ptr<DataObject> out;
    if (s.arrays.all_triangles()) {
        auto tri = build_triangle_mesh(s.arrays);
        set_mesh_vertex_map(*tri, s.vertex_map);
        out = std::move(tri);
    } else {
        auto poly = build_poly_mesh(s.arrays);
        set_mesh_vertex_map(*poly, s.vertex_map);
        out = std::move(poly);
    }
    out->set_name((vm.name().empty() ? std::string("volume") : vm.name()) + " boundary");
    return out;
}

double boundary_area(const VolumeMeshObject& vm) {
    const auto faces = vm.faces();
    const Faces& f = *faces;
    const double* P = vm.points().data();
    std::vector<double> area(f.n_faces(), 0.0);
    parallel_for_each(f.n_faces(), [&](size_t i) {
        if (boundary_side(f, i) == kNone) return;
        const auto loop = f.face(i);
        const double* a = P + 3 * size_t(loop[0]);
        double sum = 0;
        for (size_t t = 1; t + 1 < loop.size(); ++t) {
            const double* b = P + 3 * size_t(loop[t]);
            const double* c = P + 3 * size_t(loop[t + 1]);
            const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            sum += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        }
        area[i] = sum;
    });
    double total = 0;
    for (double a : area) total += a;
    return total;
}

}  // namespace of::volume

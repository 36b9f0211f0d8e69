#include "openflipper/types/halfedge_write.h"

#include <algorithm>

#include "openflipper/memory/huge_pages.h"
#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

using detail::parallel_chunks;
using HH = OpenMesh::HalfedgeHandle;
using VH = OpenMesh::VertexHandle;
using FH = OpenMesh::FaceHandle;
using EH = OpenMesh::EdgeHandle;
using Vec = OpenMesh::Vec3d;
constexpr size_t kMinFaces = 1 << 15;
constexpr size_t kMinVertices = 1 << 15;

Vec normalized(Vec n) {
    const double length = norm(n);
    return length != 0.0 ? (n *= (1.0 / length), n) : Vec(0, 0, 0);
}

// OpenMesh's TriMesh calc_face_normal(p0, p1, p2), operation for operation.
Vec triangle_normal(const Vec& p0, const Vec& p1, const Vec& p2) {
    Vec p1p0 = p0;
    p1p0 -= p1;
    Vec p1p2 = p2;
    p1p2 -= p1;
    return normalized(cross(p1p2, p1p0));
}

// OpenMesh's PolyMesh calc_face_normal (Newell's method) over the corners
// in face-vertex circulation order, operation for operation.
Vec newell_normal(const Vec* pts, const uint32_t* k, uint32_t n) {
    Vec s(0, 0, 0);
    for (uint32_t i = 0; i < n; ++i) {
        const Vec& p = pts[k[i]];
        const Vec& q = pts[k[i + 1 < n ? i + 1 : 0]];
        const Vec a = p - q, b = p + q;
        s[0] += a[1] * b[2];
        s[1] += a[2] * b[0];
        s[2] += a[0] * b[1];
    }
    return normalized(s);
}

// Advice for a property's storage, reserved for n elements.
template <class Mesh, class Handle>
void advise_property(Mesh& mesh, Handle h, size_t n) {
    auto& v = mesh.property(h).data_vector();
    memory::advise_huge_pages(v.data(), n * sizeof(*v.data()));
}

}  // namespace

template <class Mesh>
void resize_on_huge_pages(Mesh& mesh, size_t nv, size_t ne, size_t nf) {
    mesh.reserve(nv, ne, nf);  // the storage, not yet written
    if (mesh.has_vertex_normals()) advise_property(mesh, mesh.vertex_normals_pph(), nv);
    if (mesh.has_vertex_status()) advise_property(mesh, mesh.vertex_status_pph(), nv);
    if (mesh.has_face_normals()) advise_property(mesh, mesh.face_normals_pph(), nf);
    if (mesh.has_face_status()) advise_property(mesh, mesh.face_status_pph(), nf);
    if (mesh.has_edge_status()) advise_property(mesh, mesh.edge_status_pph(), ne);
    if (mesh.has_halfedge_status()) advise_property(mesh, mesh.halfedge_status_pph(), 2 * ne);
    // The items' arrays are private: their first element gives the address
    // (a vector's storage stays put within its capacity).
    const size_t ne0 = mesh.n_edges(), nf0 = mesh.n_faces();
    mesh.resize(nv, std::max<size_t>(ne0, std::min<size_t>(ne, 1)), std::max<size_t>(nf0, std::min<size_t>(nf, 1)));
    if (ne > ne0) {
        auto* e = &mesh.edge(EH(0));
        memory::advise_huge_pages(e + ne0, (ne - ne0) * sizeof(*e));
    }
    if (nf > nf0) {
        auto* f = &mesh.face(FH(0));
        memory::advise_huge_pages(f + nf0, (nf - nf0) * sizeof(*f));
    }
    mesh.resize(nv, ne, nf);
}

template <class Mesh>
void normals_from_corners(Mesh& mesh, const CleanFaces& c, const CornerTopology& t, bool vertex_normals) {
    auto& fn = mesh.property(mesh.face_normals_pph()).data_vector();
    auto& vn = mesh.property(mesh.vertex_normals_pph()).data_vector();
    const Vec* pts = mesh.property(mesh.points_pph()).data_vector().data();
    parallel_chunks(c.size(), kMinFaces, 4, [&](size_t, size_t b, size_t e) {
        for (size_t f = b; f < e; ++f) {
            const uint32_t* k = c.corners + c.offsets[f];
            fn[f] = Mesh::IsTriMesh ? triangle_normal(pts[k[0]], pts[k[1]], pts[k[2]])
                                    : newell_normal(pts, k, c.offsets[f + 1] - c.offsets[f]);
        }
    });
    if (!vertex_normals) return;
    parallel_chunks(vn.size(), kMinVertices, 4, [&](size_t, size_t b, size_t e) {
        for (size_t u = b; u < e; ++u) {
            Vec n(0, 0, 0);
            for (uint32_t i = t.star_start[u]; i < t.star_start[u + 1]; ++i) n += fn[t.face(t.star[i])];
            const double l = n.norm();
            if (l != 0.0) n /= l;
            vn[u] = n;
        }
    });
}

template <class Mesh>
void write_connectivity(Mesh& mesh, const CleanFaces& c, CornerTopology& t) {
    const size_t nv = t.star_start.size() - 1;
    // A vertex's halfedge: the one of its last corner, or on the boundary the boundary one leaving it.
    parallel_chunks(nv, kMinVertices, 4, [&](size_t, size_t b, size_t e) {
        for (size_t u = b; u < e; ++u)
            if (t.star_start[u + 1] > t.star_start[u])
                mesh.set_halfedge_handle(VH(int(u)), HH(int(t.he[t.star[t.star_start[u + 1] - 1]])));
    });
    for (const auto& bd : t.boundary) mesh.set_halfedge_handle(VH(int(bd.vertex)), HH(int(t.he[bd.in_corner] ^ 1u)));
    IndexBuffer().swap(t.star);
    IndexBuffer().swap(t.star_start);

    resize_on_huge_pages(mesh, nv, t.n_edges, c.size());
    // Each face writes its own halfedges (set_next also sets the next one's prev, in the same face).
    parallel_chunks(c.size(), kMinFaces, 4, [&](size_t, size_t b, size_t e) {
        for (size_t f = b; f < e; ++f) {
            for (uint32_t k = c.offsets[f]; k < c.offsets[f + 1]; ++k) {
                const HH h{int(t.he[k])};
                const uint32_t s = t.succ(k);
                mesh.set_vertex_handle(h, VH(int(c.corners[s])));
                mesh.set_face_handle(h, FH(int(f)));
                mesh.set_next_halfedge_handle(h, HH(int(t.he[s])));
            }
            mesh.set_halfedge_handle(FH(int(f)), HH(int(t.he[c.offsets[f + 1] - 1])));
        }
    });
    // Boundary halfedges (face left invalid by resize): the one arriving at u
    // goes on with the one leaving u. Each is written by the vertex it arrives
    // at (to, next) and the one it leaves (prev): different fields.
    parallel_chunks(t.boundary.size(), kMinVertices, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const auto& bd = t.boundary[i];
            const HH in{int(t.he[bd.out_corner] ^ 1u)}, out{int(t.he[bd.in_corner] ^ 1u)};
            mesh.set_vertex_handle(in, VH(int(bd.vertex)));
            mesh.set_next_halfedge_handle(in, out);
        }
    });
}

template void resize_on_huge_pages(TriMesh&, size_t, size_t, size_t);
template void resize_on_huge_pages(PolyMesh&, size_t, size_t, size_t);
template void normals_from_corners(TriMesh&, const CleanFaces&, const CornerTopology&, bool);
template void normals_from_corners(PolyMesh&, const CleanFaces&, const CornerTopology&, bool);
template void write_connectivity(TriMesh&, const CleanFaces&, CornerTopology&);
template void write_connectivity(PolyMesh&, const CleanFaces&, CornerTopology&);

}  // namespace of

#include "openflipper/types/mesh_normals.h"

#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

constexpr size_t kMinItems = 1 << 14;  // per chunk: below this, threads cost more than they save

template <class Mesh>
void update(Mesh& mesh) {
    if (!mesh.has_face_normals()) return;
    detail::parallel_chunks(mesh.n_faces(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
        for (size_t f = b; f < e; ++f) {
            const typename Mesh::FaceHandle fh{int(f)};
            if (!mesh.status(fh).deleted()) mesh.set_normal(fh, mesh.calc_face_normal(fh));  // faces_sbegin skips deleted
        }
    });
    if (mesh.has_vertex_normals())
        detail::parallel_chunks(mesh.n_vertices(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
            for (size_t v = b; v < e; ++v) {
                const typename Mesh::VertexHandle vh{int(v)};
                mesh.set_normal(vh, mesh.calc_vertex_normal(vh));
            }
        });
    if (mesh.has_halfedge_normals()) mesh.update_halfedge_normals();
}

}  // namespace

void update_normals_parallel(TriMesh& mesh) { update(mesh); }
void update_normals_parallel(PolyMesh& mesh) { update(mesh); }

}  // namespace of

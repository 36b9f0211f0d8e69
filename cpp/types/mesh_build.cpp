#include "openflipper/types/mesh_build.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>

#include "openflipper/core/errors.h"
#include "openflipper/types/corner_topology.h"
#include "openflipper/types/face_clean.h"
#include "openflipper/types/halfedge_write.h"
#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

using detail::parallel_chunks;

// Positions and the file's vertex attributes, straight into the
// property arrays (the mesh already has a.n_vertices() vertices).
// points_adopted: the mesh already holds a's points (moved in).
template <class Obj>
void copy_vertex_attributes(Obj& obj, const MeshArrays& a, size_t nv, bool points_adopted = false) {
    auto& mesh = obj.mesh();
    if (!a.vertex_colors.empty()) mesh.request_vertex_colors();
    if (!a.vertex_texcoords.empty()) mesh.request_vertex_texcoords2D();
    auto* pts = mesh.property(mesh.points_pph()).data_vector().data();
    auto* src = mesh.property(obj.vertex_source_index()).data_vector().data();
    auto* nrm = mesh.property(mesh.vertex_normals_pph()).data_vector().data();
    auto* col = mesh.has_vertex_colors() ? mesh.property(mesh.vertex_colors_pph()).data_vector().data() : nullptr;
    auto* tex = mesh.has_vertex_texcoords2D() ? mesh.property(mesh.vertex_texcoords2D_pph()).data_vector().data() : nullptr;
    parallel_chunks(nv, 1 << 16, 4, [&](size_t, size_t b, size_t e) {
        if (!points_adopted)
            for (size_t v = b; v < e; ++v) pts[v] = {a.points[3 * v], a.points[3 * v + 1], a.points[3 * v + 2]};
        std::fill(src + b, src + e, 0);  // original vertices
        if (!a.vertex_normals.empty())
            for (size_t v = b; v < e; ++v) nrm[v] = {a.vertex_normals[3 * v], a.vertex_normals[3 * v + 1], a.vertex_normals[3 * v + 2]};
        if (col)
            for (size_t v = b; v < e; ++v)
                col[v] = {a.vertex_colors[4 * v], a.vertex_colors[4 * v + 1], a.vertex_colors[4 * v + 2], a.vertex_colors[4 * v + 3]};
        if (tex)
            for (size_t v = b; v < e; ++v) tex[v] = {a.vertex_texcoords[2 * v], a.vertex_texcoords[2 * v + 1]};
    });
}

template <class Obj>
void copy_face_colors(Obj& obj, const MeshArrays& a, const CleanFaces& c, size_t f, OpenMesh::FaceHandle fh) {
    const float* col = &a.face_colors[4 * size_t(c.source(f))];
    obj.mesh().set_color(fh, {col[0], col[1], col[2], col[3]});
}

// The file's texcoord of cleaned corner k.
OpenMesh::Vec2f file_uv(const MeshArrays& a, const CleanFaces& c, size_t k) {
    const size_t src = c.corner_source(k);
    return {a.corner_texcoords[2 * src], a.corner_texcoords[2 * src + 1]};
}

// OpenMesh keeps a halfedge's texcoord for the vertex it points to, in its
// face; corner k is the halfedge corner[k] -> corner[succ(k)].
template <class Mesh>
void copy_corner_texcoords(Mesh& mesh, const MeshArrays& a, const CleanFaces& c, const CornerTopology& t) {
    mesh.request_halfedge_texcoords2D();
    auto* tex = mesh.property(mesh.halfedge_texcoords2D_pph()).data_vector().data();
    parallel_chunks(c.n_corners(), 1 << 16, 4, [&](size_t, size_t b, size_t e) {
        for (size_t k = b; k < e; ++k) tex[t.he[k]] = file_uv(a, c, t.succ(uint32_t(k)));
    });
}

// The same for a face add_face made from corners [first, first + n) (vs: their vertices).
template <class Mesh>
void set_face_texcoords(Mesh& mesh, const MeshArrays& a, const CleanFaces& c, uint32_t first,
                        const std::vector<OpenMesh::VertexHandle>& vs, OpenMesh::FaceHandle fh) {
    for (auto h : mesh.fh_range(fh)) {
        const auto to = mesh.to_vertex_handle(h);
        for (size_t i = 0; i < vs.size(); ++i)
            if (vs[i] == to) mesh.set_texcoord2D(h, file_uv(a, c, first + i));
    }
}

// a with the split vertices appended (copies of their attributes) and the
// cleaned faces re-pointed at them.
MeshArrays apply_splits(const MeshArrays& a, const CleanFaces& c, const FanSplits& s) {
    MeshArrays b;
    const size_t nv = a.n_vertices();
    auto extend = [&](const auto& src, auto& dst, size_t dim) {
        if (src.empty()) return;
        dst = src;
        for (uint32_t v : s.vertex_of) dst.insert(dst.end(), src.begin() + ptrdiff_t(dim * v), src.begin() + ptrdiff_t(dim * (v + 1)));
    };
    extend(a.points, b.points, 3);
    extend(a.vertex_normals, b.vertex_normals, 3);
    extend(a.vertex_colors, b.vertex_colors, 4);
    extend(a.vertex_texcoords, b.vertex_texcoords, 2);
    b.face_offsets.assign(c.offsets, c.offsets + c.size() + 1);
    b.face_indices.assign(c.corners, c.corners + c.n_corners());
    for (auto [k, v] : s.moves) b.face_indices[k] = uint32_t(nv + v);
    if (!a.corner_texcoords.empty()) {  // in the cleaned corners' order, as the faces are now
        b.corner_texcoords.reserve(2 * c.n_corners());
        for (size_t k = 0; k < c.n_corners(); ++k) {
            const auto uv = file_uv(a, c, k);
            b.corner_texcoords.insert(b.corner_texcoords.end(), {uv[0], uv[1]});
        }
    }
    if (!a.face_colors.empty())
        for (size_t f = 0; f < c.size(); ++f)
            b.face_colors.insert(b.face_colors.end(), a.face_colors.begin() + ptrdiff_t(4 * c.source(f)),
                                 a.face_colors.begin() + ptrdiff_t(4 * c.source(f) + 4));
    return b;
}

// Any input: face by face through add_face; a face add_face rejects
// (non-manifold edge or vertex) gets its own copies of its vertices,
// remembering where they came from.
template <class Obj>
void build_incremental(Obj& obj, const MeshArrays& a, const CleanFaces& c, LoadRepairs* repairs) {
    auto& mesh = obj.mesh();
    mesh.reserve(a.n_vertices(), c.n_corners(), c.size());
    mesh.resize(a.n_vertices(), 0, 0);
    copy_vertex_attributes(obj, a, a.n_vertices());
    const bool face_colors = !a.face_colors.empty();
    if (face_colors) mesh.request_face_colors();
    const bool normals = !a.vertex_normals.empty();
    const bool corner_uv = !a.corner_texcoords.empty();
    if (corner_uv) mesh.request_halfedge_texcoords2D();
    omerr().disable();  // failed add_face is handled below, not printed
    std::vector<OpenMesh::VertexHandle> hs;
    for (size_t f = 0; f < c.size(); ++f) {
        hs.clear();
        for (uint32_t i = c.offsets[f]; i < c.offsets[f + 1]; ++i) hs.push_back(OpenMesh::VertexHandle(int(c.corners[i])));
        auto fh = mesh.add_face(hs);
        const std::vector<OpenMesh::VertexHandle>* used = &hs;
        std::vector<OpenMesh::VertexHandle> copies;
        if (!fh.is_valid()) {
            for (auto vh : hs) {
                const auto p = mesh.point(vh);  // a copy: add_vertex may reallocate the points
                auto cv = mesh.add_vertex(p);
                mesh.property(obj.vertex_source_index(), cv) = vh.idx() + 1;  // a copy of vh
                if (mesh.has_vertex_colors()) mesh.set_color(cv, mesh.color(vh));
                if (normals) mesh.set_normal(cv, mesh.normal(vh));
                if (mesh.has_vertex_texcoords2D()) mesh.set_texcoord2D(cv, mesh.texcoord2D(vh));
                copies.push_back(cv);
            }
            if (repairs) repairs->split_vertices += copies.size();
            fh = mesh.add_face(copies);
            used = &copies;
        }
        if (fh.is_valid() && face_colors) copy_face_colors(obj, a, c, f, fh);
        if (fh.is_valid() && corner_uv) set_face_texcoords(mesh, a, c, c.offsets[f], *used, fh);
    }
    omerr().enable();
}

// Manifold input is linked from the arrays (corner_topology) and written
// straight into OpenMesh's storage (halfedge_write), with the numbering
// add_face would give. Returns false, with the mesh untouched, when it
// cannot be: splits then hold the vertices to split first, if that helps.
// adopt (a's own points, or null): moved into the mesh instead of copied.
template <class Obj>
bool build_direct(Obj& obj, const MeshArrays& a, const CleanFaces& c, FanSplits& splits, PointBuffer* adopt = nullptr) {
    const size_t nv = a.n_vertices();
    CornerTopology t;
    if (link_corners(c, nv, t, splits) != Linked::Ok) return false;
    // Vertices and faces first, with their attributes and normals; then
    // the edges, once the stars are freed.
    auto& mesh = obj.mesh();
    if (adopt) mesh.property(mesh.points_pph()).data_vector().swap(adopt->points());  // resize keeps it
    resize_on_huge_pages(mesh, nv, 0, c.size());
    copy_vertex_attributes(obj, a, nv, adopt != nullptr);
    if (!a.face_colors.empty()) {
        mesh.request_face_colors();
        for (size_t f = 0; f < c.size(); ++f) copy_face_colors(obj, a, c, f, OpenMesh::FaceHandle(int(f)));
    }
    normals_from_corners(mesh, c, t, a.vertex_normals.empty());
    write_connectivity(mesh, c, t);
    if (!a.corner_texcoords.empty()) copy_corner_texcoords(mesh, a, c, t);
    return true;
}

// Every attribute array empty or sized for its elements: readers and
// numpy callers build the arrays separately, and the copies trust them.
void check_attribute_sizes(const MeshArrays& a) {
    auto check = [](const auto& v, size_t per, size_t n, const char* what, const char* of_what) {
        if (!v.empty() && v.size() != per * n)
            throw InvalidInput(std::string(what) + " given for " + std::to_string(v.size() / per) + " " + of_what +
                               ", the mesh has " + std::to_string(n));
    };
    const size_t nv = a.n_vertices(), nf = a.n_faces();
    check(a.vertex_normals, 3, nv, "vertex normals", "vertices");
    check(a.vertex_colors, 4, nv, "vertex colors", "vertices");
    check(a.vertex_texcoords, 2, nv, "vertex texcoords", "vertices");
    check(a.face_colors, 4, nf, "face colors", "faces");
    check(a.corner_texcoords, 2, a.face_indices.size(), "corner texcoords", "face corners");
    if (nf && (a.face_offsets.front() != 0 || a.face_offsets.back() != a.face_indices.size()))
        throw InvalidInput("face offsets do not span the face indices");
}

// What every build needs of its arrays; throws InvalidInput.
// known: what the reader found (it checked the indices), else scanned now.
FaceFacts validate(const MeshArrays& a, const std::optional<FaceFacts>& known = std::nullopt) {
    check_attribute_sizes(a);
    const size_t nv = a.n_vertices();
    const FaceFacts facts = known ? *known : scan_faces(a);
    if (!facts.in_range)
        for (uint32_t i : a.face_indices)
            if (i >= nv)
                throw InvalidInput("face index " + std::to_string(i) + " out of range (the mesh has " + std::to_string(nv) + " vertices)");
    return facts;
}

// Builds obj's empty mesh from validated arrays and their cleaned faces.
template <class Obj>
void fill(Obj& obj, const MeshArrays& a, const CleanFaces& c, LoadRepairs* repairs, PointBuffer* adopt = nullptr) {
    const size_t nv = a.n_vertices();
    auto& mesh = obj.mesh();
    FanSplits splits;
    if (build_direct(obj, a, c, splits, adopt)) return;
    if (!splits.vertex_of.empty()) {
        // Closed fans beside other fans: build from arrays with those split off.
        const MeshArrays b = apply_splits(a, c, splits);
        CleanFaces cb;  // c's faces re-pointed at new vertices: still clean
        clean_faces(b, {true, c.triangles && c.size() > 0, c.triangles}, false, nullptr, cb);
        FanSplits again;
        if (!build_direct(obj, b, cb, again)) {
            build_incremental(obj, b, cb, repairs);
            mesh.update_face_normals();
            if (b.vertex_normals.empty()) mesh.update_vertex_normals();
        }
        // Split vertices (and add_face's copies of them) point at the file's vertex.
        for (size_t v = nv; v < mesh.n_vertices(); ++v) {
            int& src = mesh.property(obj.vertex_source_index(), OpenMesh::VertexHandle(int(v)));
            if (v < nv + splits.vertex_of.size()) src = int(splits.vertex_of[v - nv]) + 1;
            else if (src > int(nv)) src = int(splits.vertex_of[size_t(src - 1) - nv]) + 1;
        }
        if (repairs) repairs->split_vertices += splits.vertex_of.size();
        return;
    }
    build_incremental(obj, a, c, repairs);
    mesh.update_face_normals();
    if (a.vertex_normals.empty()) mesh.update_vertex_normals();
}

// The faces of obj into a (which has its points; with per-corner texcoords
// when corner_uv). source_indices: see to_source_arrays.
template <class Obj>
MeshArrays faces_of(const Obj& obj, bool source_indices, MeshArrays a, bool corner_uv);

template <class Obj>
MeshArrays arrays_of(const Obj& obj, bool source_indices, bool geometry_only = false) {
    const auto& mesh = obj.mesh();
    MeshArrays a;
    a.points.resize(3 * mesh.n_vertices());
    std::copy_n(mesh.points()[0].data(), a.points.size(), a.points.begin());
    if (geometry_only) return faces_of(obj, source_indices, std::move(a), false);
    a.vertex_normals.resize(3 * mesh.n_vertices());
    std::copy_n(mesh.vertex_normals()[0].data(), a.vertex_normals.size(), a.vertex_normals.begin());
    if (mesh.has_vertex_colors()) {
        a.vertex_colors.resize(4 * mesh.n_vertices());
        std::copy_n(mesh.vertex_colors()[0].data(), a.vertex_colors.size(), a.vertex_colors.begin());
    }
    if (mesh.has_vertex_texcoords2D()) {
        a.vertex_texcoords.resize(2 * mesh.n_vertices());
        std::copy_n(mesh.texcoords2D()[0].data(), a.vertex_texcoords.size(), a.vertex_texcoords.begin());
    }
    if (mesh.has_face_colors()) {
        a.face_colors.resize(4 * mesh.n_faces());
        for (auto fh : mesh.faces()) std::copy_n(mesh.color(fh).data(), 4, &a.face_colors[4 * size_t(fh.idx())]);
    }
    return faces_of(obj, source_indices, std::move(a), mesh.has_halfedge_texcoords2D());
}

template <class Obj>
MeshArrays faces_of(const Obj& obj, bool source_indices, MeshArrays a, bool corner_uv) {
    const auto& mesh = obj.mesh();
    if (corner_uv) a.corner_texcoords.reserve(2 * mesh.n_halfedges());  // 2 per face corner
    a.face_offsets.reserve(mesh.n_faces() + 1);
    a.face_indices.reserve(mesh.n_halfedges() / 2 + mesh.n_faces());
    a.face_offsets.push_back(0);
    // Source mode: a split copy maps back to its original; the copies are
    // then unreferenced and dropped (readers append them after the originals).
    const int nv = int(mesh.n_vertices());
    auto source_of = [&](OpenMesh::VertexHandle vh) {
        int src = mesh.property(obj.vertex_source_index(), vh) - 1;
        return source_indices && src >= 0 && src < nv ? src : vh.idx();
    };
    int kept = nv;
    if (source_indices)
        while (kept > 0 && source_of(OpenMesh::VertexHandle(kept - 1)) != kept - 1) --kept;
    for (auto fh : mesh.faces()) {
        for (auto h : mesh.fh_range(fh)) {  // the face's vertices are its halfedges' to-vertices, in order
            a.face_indices.push_back(uint32_t(source_of(mesh.to_vertex_handle(h))));
            if (corner_uv) a.corner_texcoords.insert(a.corner_texcoords.end(), mesh.texcoord2D(h).data(), mesh.texcoord2D(h).data() + 2);
        }
        a.face_offsets.push_back(uint32_t(a.face_indices.size()));
    }
    if (mesh.n_faces() == 0) a.face_offsets.clear();
    if (kept < nv) a.points.resize(3 * size_t(kept));
    return a;
}

template <class Obj>
std::unique_ptr<Obj> build_now(const MeshArrays& a, bool triangulate, LoadRepairs* repairs) {
    const FaceFacts facts = validate(a);
    CleanFaces c;
    clean_faces(a, facts, triangulate, repairs, c);
    auto obj = std::make_unique<Obj>();
    fill(*obj, a, c, repairs);
    return obj;
}

template <class Obj>
void build_from_pending(Obj& obj, PendingMesh& p, LoadRepairs* repairs) {
    const CleanFaces& c = pending_faces(p);
    if (repairs) *repairs += p.repairs;
    fill(obj, p.arrays, c, repairs, &p.arrays.points);
}

}  // namespace

std::unique_ptr<TriangleMeshObject> build_triangle_mesh(const MeshArrays& a, LoadRepairs* repairs) {
    return build_now<TriangleMeshObject>(a, true, repairs);
}

std::unique_ptr<PolyMeshObject> build_poly_mesh(const MeshArrays& a, LoadRepairs* repairs) {
    return build_now<PolyMeshObject>(a, false, repairs);
}

std::unique_ptr<DataObject> build_mesh(const MeshArrays& a, bool force_triangles, LoadRepairs* repairs) {
    if (force_triangles || a.all_triangles()) return build_triangle_mesh(a, repairs);
    return build_poly_mesh(a, repairs);
}

std::unique_ptr<DataObject> make_pending_mesh(MeshArrays&& a, bool force_triangles, std::string path, std::string plugin,
                                              const std::optional<FaceFacts>& known, const LoadRepairs& by_reader) {
    auto p = std::make_shared<PendingMesh>();
    p->repairs = by_reader;
    p->facts = validate(a, known);
    p->triangulate = force_triangles || p->facts.triangles;
    p->arrays = std::move(a);
    p->path = std::move(path);
    p->plugin = std::move(plugin);
    if (p->triangulate) return std::make_unique<TriangleMeshObject>(std::move(p));
    return std::make_unique<PolyMeshObject>(std::move(p));
}

const CleanFaces& pending_faces(PendingMesh& p) {
    if (!p.faces) clean_faces(p.arrays, p.facts, p.triangulate, &p.repairs, p.faces.emplace());
    return *p.faces;
}

void build_pending_mesh(TriangleMeshObject& obj, PendingMesh& p, LoadRepairs* repairs) { build_from_pending(obj, p, repairs); }
void build_pending_mesh(PolyMeshObject& obj, PendingMesh& p, LoadRepairs* repairs) { build_from_pending(obj, p, repairs); }

namespace {

// Pending: the file's points and the faces the mesh will have, which is
// what the built mesh's source arrays hold.
template <class Obj>
MeshArrays geometry_of(const Obj& obj, bool source_indices) {
    MeshArrays a;
    auto of_file = [&](PendingMesh& p) {
        const CleanFaces& c = pending_faces(p);
        a.points = p.arrays.points;
        if (c.size() == 0) return;
        a.face_offsets.assign(c.offsets, c.offsets + c.size() + 1);
        a.face_indices.assign(c.corners, c.corners + c.n_corners());
    };
    if (obj.with_pending(of_file)) return a;
    return arrays_of(obj, source_indices, true);
}

}  // namespace

MeshArrays to_geometry(const TriangleMeshObject& m) { return geometry_of(m, false); }
MeshArrays to_geometry(const PolyMeshObject& m) { return geometry_of(m, false); }
MeshArrays to_source_geometry(const TriangleMeshObject& m) { return geometry_of(m, true); }
MeshArrays to_source_geometry(const PolyMeshObject& m) { return geometry_of(m, true); }
MeshArrays to_arrays(const TriangleMeshObject& m) { return arrays_of(m, false); }
MeshArrays to_arrays(const PolyMeshObject& m) { return arrays_of(m, false); }
MeshArrays to_source_arrays(const TriangleMeshObject& m) { return arrays_of(m, true); }
MeshArrays to_source_arrays(const PolyMeshObject& m) { return arrays_of(m, true); }

}  // namespace of

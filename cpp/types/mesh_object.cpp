#include "openflipper/types/mesh_object.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/types/mesh_build.h"

#include <algorithm>

namespace of {

template <>
const char* MeshObject<TriMesh>::kTypeName = "TriangleMesh";
template <>
const char* MeshObject<PolyMesh>::kTypeName = "PolyMesh";

template <class M>
MeshObject<M>::MeshObject() : DataObject(kTypeName) {
    add_properties();
}

template <class M>
MeshObject<M>::MeshObject(std::shared_ptr<PendingMesh> pending) : MeshObject() {
    pending_ = std::move(pending);
    pending_flag_.store(pending_ != nullptr, std::memory_order_release);
}

template <class M>
MeshObject<M>::~MeshObject() = default;

template <class M>
void MeshObject<M>::build_pending() const {
    if (builder_.load() == std::this_thread::get_id()) return;  // mesh() within the build itself
    LoadRepairs repairs;
    std::shared_ptr<PendingMesh> built;
    {
        std::lock_guard lock(build_mutex_);
        if (!pending_) return;
        builder_.store(std::this_thread::get_id());
        struct Done {
            const MeshObject* o;
            ~Done() { o->builder_.store(std::thread::id{}); }
        } done{this};
        build_pending_mesh(const_cast<MeshObject&>(*this), *pending_, &repairs);
        load_repairs_ = repairs;
        built = std::move(pending_);
        pending_flag_.store(false, std::memory_order_release);
    }
    // Logged after the lock: a log sink may wait for Python's GIL, whose
    // holder may be waiting for this lock.
    if (repairs.any())
        Logger::instance().warning(built->plugin, built->path + ": repaired while building the mesh (info()['load_repairs']): " +
                                                      describe(repairs));
}

template <class M>
LoadRepairs MeshObject<M>::load_repairs() const {
    LoadRepairs r;
    if (with_pending([&](PendingMesh& p) { pending_faces(p), r = p.repairs; })) return r;
    return load_repairs_;
}

template <class M>
size_t MeshObject<M>::n_faces() const {
    size_t n = 0;
    if (with_pending([&](PendingMesh& p) { n = pending_faces(p).size(); })) return n;
    return mesh().n_faces();
}

template <class M>
void MeshObject<M>::add_properties() {
    mesh_->request_vertex_normals();
    mesh_->request_face_normals();
    mesh_->add_property(v_selected_, "v:selected");
    mesh_->add_property(e_selected_, "e:selected");
    mesh_->add_property(h_selected_, "h:selected");
    mesh_->add_property(f_selected_, "f:selected");
    mesh_->add_property(v_feature_, "v:feature");
    mesh_->add_property(e_feature_, "e:feature");
    mesh_->add_property(v_source_, "v:source_index");
}

template <class M>
BoundingBox MeshObject<M>::bounding_box() const {
    BoundingBox b;
    auto of_file = [&](const PendingMesh& p) {  // the same box: a build's split vertices copy positions
        for (size_t i = 0; i < p.arrays.points.size(); i += 3) b.extend(&p.arrays.points[i]);
    };
    if (with_pending(of_file)) return b;
    const Mesh& m = mesh();
    for (auto vh : m.vertices()) b.extend(m.point(vh).data());
    return b;
}

template <class M>
std::unique_ptr<DataObject> MeshObject<M>::clone() const {
    auto copy = std::make_unique<MeshObject<M>>();
    copy_base_into(*copy);
    // OpenMesh's assignment copies connectivity and every property; the
    // property handles are the same because they were added in the same order.
    *copy->mesh_ = mesh();
    copy->load_repairs_ = load_repairs();  // once built
    return copy;
}

template <class M>
void MeshObject<M>::assign_data(const DataObject& src) {
    auto* other = dynamic_cast<const MeshObject<M>*>(&src);
    if (!other) throw InvalidInput("assign_data: cannot assign a " + src.type_name() + " to a " + type_name());
    if (other == this) return;
    // Into fresh storage: views of the old arrays keep theirs.
    auto fresh = std::make_shared<Mesh>();
    *fresh = other->mesh();  // as clone()
    {
        std::lock_guard lock(build_mutex_);  // replaced, so never built
        pending_.reset();
        pending_flag_.store(false, std::memory_order_release);
        mesh_ = std::move(fresh);
    }
    drop_face_cache();
}

template <class M>
void MeshObject<M>::swap_data(DataObject& other_obj) {
    auto* other = dynamic_cast<MeshObject<M>*>(&other_obj);
    if (!other) throw InvalidInput("swap_data: cannot swap a " + other_obj.type_name() + " with a " + type_name());
    if (other == this) return;
    build_if_pending();
    other->build_if_pending();
    std::swap(mesh_, other->mesh_);
    // Storage still held elsewhere (numpy views taken before, a reader's
    // snapshot) stays with its holders: other, the undo step, gets a copy,
    // so writes through a stale view reach neither this mesh nor its undo.
    if (other->mesh_.use_count() > 1) other->mesh_ = std::make_shared<M>(*other->mesh_);
    drop_face_cache();
    other->drop_face_cache();
}

template <class M>
void MeshObject<M>::drop_face_cache() {
    std::lock_guard lock(cache_mutex_);
    face_cache_.reset();
}

template <class M>
size_t MeshObject<M>::data_bytes() const {
    size_t bytes = sizeof(*this);
    auto of_file = [&](const PendingMesh& p) {
        const MeshArrays& a = p.arrays;
        bytes += (a.points.size() + a.vertex_normals.size()) * sizeof(double) + (a.face_offsets.size() + a.face_indices.size()) * 4 +
                 (a.vertex_colors.size() + a.face_colors.size() + a.vertex_texcoords.size() + a.corner_texcoords.size()) * 4;
    };
    if (with_pending(of_file)) return bytes;
    // points + normals + status + masks per vertex; connectivity + props per halfedge, edge, face.
    return sizeof(*this) + mesh_->n_vertices() * (2 * sizeof(typename M::Point) + 16) + mesh_->n_halfedges() * 20 +
           mesh_->n_edges() * 4 + mesh_->n_faces() * (sizeof(typename M::Normal) + 8);
}

namespace {

constexpr UpdateType kGeometryPart = UpdateType::Geometry | UpdateType::Normals;

bool is_geometry_part(UpdateType update) { return any(update) && (update & kGeometryPart) == update; }

template <class M>
struct GeometryPart : DataPart {
    std::vector<typename M::Point> points;
    std::vector<typename M::Normal> vertex_normals, face_normals;
    size_t bytes() const override {
        return sizeof(*this) + points.size() * sizeof(typename M::Point) +
               (vertex_normals.size() + face_normals.size()) * sizeof(typename M::Normal);
    }
};

// The mesh's own arrays of the geometry part.
template <class M>
auto& points_of(M& m) { return m.property(m.points_pph()).data_vector(); }
template <class M>
auto& vertex_normals_of(M& m) { return m.property(m.vertex_normals_pph()).data_vector(); }
template <class M>
auto& face_normals_of(M& m) { return m.property(m.face_normals_pph()).data_vector(); }

}  // namespace

template <class M>
std::unique_ptr<DataPart> MeshObject<M>::save_part(UpdateType update) const {
    if (!is_geometry_part(update)) return nullptr;
    build_if_pending();
    auto part = std::make_unique<GeometryPart<M>>();
    part->points = points_of(*mesh_);
    part->vertex_normals = vertex_normals_of(*mesh_);
    part->face_normals = face_normals_of(*mesh_);
    return part;
}

template <class M>
bool MeshObject<M>::assign_part(const DataObject& src, UpdateType update) {
    auto* other = dynamic_cast<const MeshObject<M>*>(&src);
    if (other) build_if_pending(), other->build_if_pending();
    if (!other || !is_geometry_part(update) || other->mesh_->n_vertices() != mesh_->n_vertices() ||
        other->mesh_->n_faces() != mesh_->n_faces())
        return false;
    std::copy(points_of(*other->mesh_).begin(), points_of(*other->mesh_).end(), points_of(*mesh_).begin());
    std::copy(vertex_normals_of(*other->mesh_).begin(), vertex_normals_of(*other->mesh_).end(), vertex_normals_of(*mesh_).begin());
    std::copy(face_normals_of(*other->mesh_).begin(), face_normals_of(*other->mesh_).end(), face_normals_of(*mesh_).begin());
    return true;
}

template <class M>
void MeshObject<M>::swap_part(DataPart& part) {
    auto* g = dynamic_cast<GeometryPart<M>*>(&part);
    if (!g) throw InvalidInput("undo: the saved state is not of a " + type_name());
    build_if_pending();
    if (g->points.size() != mesh_->n_vertices() || g->face_normals.size() != mesh_->n_faces())
        throw InvalidInput("undo: '" + name() + "' has " + std::to_string(mesh_->n_vertices()) + " vertices and " +
                           std::to_string(mesh_->n_faces()) + " faces, the saved positions are for " +
                           std::to_string(g->points.size()) + " and " + std::to_string(g->face_normals.size()) +
                           " (changed outside undo?)");
    // In place, element by element: numpy views of the arrays stay valid.
    std::swap_ranges(g->points.begin(), g->points.end(), points_of(*mesh_).begin());
    std::swap_ranges(g->vertex_normals.begin(), g->vertex_normals.end(), vertex_normals_of(*mesh_).begin());
    std::swap_ranges(g->face_normals.begin(), g->face_normals.end(), face_normals_of(*mesh_).begin());
}

template <class M>
std::shared_ptr<const FaceIndexArrays> MeshObject<M>::face_index_arrays() const {
    build_if_pending();
    std::lock_guard lock(cache_mutex_);
    uint64_t v = version(UpdateType::Topology);
    if (face_cache_ && face_cache_->topology_version == v) return face_cache_;
    auto c = std::make_shared<FaceIndexArrays>();
    c->topology_version = v;
    c->offsets.reserve(mesh_->n_faces() + 1);
    c->indices.reserve(mesh_->n_faces() * 3);
    c->offsets.push_back(0);
    for (auto fh : mesh_->faces()) {
        for (auto vh : mesh_->fv_range(fh)) c->indices.push_back(vh.idx());
        c->offsets.push_back(int32_t(c->indices.size()));
        c->all_triangles = c->all_triangles && c->offsets.back() - c->offsets[c->offsets.size() - 2] == 3;
    }
    face_cache_ = c;
    return c;
}

template class MeshObject<TriMesh>;
template class MeshObject<PolyMesh>;

TriangleMeshObject* as_triangle_mesh(DataObject* obj) { return dynamic_cast<TriangleMeshObject*>(obj); }
PolyMeshObject* as_poly_mesh(DataObject* obj) { return dynamic_cast<PolyMeshObject*>(obj); }
const TriangleMeshObject* as_triangle_mesh(const DataObject* obj) {
    return dynamic_cast<const TriangleMeshObject*>(obj);
}
const PolyMeshObject* as_poly_mesh(const DataObject* obj) { return dynamic_cast<const PolyMeshObject*>(obj); }

}  // namespace of

#include "openflipper/types/mesh_object.h"

#include "openflipper/core/errors.h"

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
    for (auto vh : mesh_->vertices()) b.extend(mesh_->point(vh).data());
    return b;
}

template <class M>
std::unique_ptr<DataObject> MeshObject<M>::clone() const {
    auto copy = std::make_unique<MeshObject<M>>();
    copy_base_into(*copy);
    // OpenMesh's assignment copies connectivity and every property; the
    // property handles are the same because they were added in the same order.
    *copy->mesh_ = *mesh_;
    return copy;
}

template <class M>
void MeshObject<M>::assign_data(const DataObject& src) {
    auto* other = dynamic_cast<const MeshObject<M>*>(&src);
    if (!other) throw InvalidInput("assign_data: cannot assign a " + src.type_name() + " to a " + type_name());
    if (other == this) return;
    // Into fresh storage: views of the old arrays keep theirs.
    auto fresh = std::make_shared<Mesh>();
    *fresh = *other->mesh_;  // as clone()
    mesh_ = std::move(fresh);
    drop_face_cache();
}

template <class M>
void MeshObject<M>::swap_data(DataObject& other_obj) {
    auto* other = dynamic_cast<MeshObject<M>*>(&other_obj);
    if (!other) throw InvalidInput("swap_data: cannot swap a " + other_obj.type_name() + " with a " + type_name());
    if (other == this) return;
    std::swap(mesh_, other->mesh_);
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
    auto part = std::make_unique<GeometryPart<M>>();
    part->points = points_of(*mesh_);
    part->vertex_normals = vertex_normals_of(*mesh_);
    part->face_normals = face_normals_of(*mesh_);
    return part;
}

template <class M>
bool MeshObject<M>::assign_part(const DataObject& src, UpdateType update) {
    auto* other = dynamic_cast<const MeshObject<M>*>(&src);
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

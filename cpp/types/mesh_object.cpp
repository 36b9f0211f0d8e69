#include "openflipper/types/mesh_object.h"

#include "openflipper/core/errors.h"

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
    mesh_.request_vertex_normals();
    mesh_.request_face_normals();
    mesh_.add_property(v_selected_, "v:selected");
    mesh_.add_property(e_selected_, "e:selected");
    mesh_.add_property(h_selected_, "h:selected");
    mesh_.add_property(f_selected_, "f:selected");
    mesh_.add_property(v_feature_, "v:feature");
    mesh_.add_property(e_feature_, "e:feature");
    mesh_.add_property(v_source_, "v:source_index");
}

template <class M>
BoundingBox MeshObject<M>::bounding_box() const {
    BoundingBox b;
    for (auto vh : mesh_.vertices()) b.extend(mesh_.point(vh).data());
    return b;
}

template <class M>
std::unique_ptr<DataObject> MeshObject<M>::clone() const {
    auto copy = std::make_unique<MeshObject<M>>();
    copy_base_into(*copy);
    // OpenMesh's assignment copies connectivity and every property; the
    // property handles are the same because they were added in the same order.
    copy->mesh_ = mesh_;
    return copy;
}

template <class M>
void MeshObject<M>::assign_data(const DataObject& src) {
    auto* other = dynamic_cast<const MeshObject<M>*>(&src);
    if (!other) throw InvalidInput("assign_data: cannot assign a " + src.type_name() + " to a " + type_name());
    if (other == this) return;
    mesh_ = other->mesh_;
}

template <class M>
size_t MeshObject<M>::data_bytes() const {
    // points + normals + status + masks per vertex; connectivity + props per halfedge, edge, face.
    return sizeof(*this) + mesh_.n_vertices() * (2 * sizeof(typename M::Point) + 16) + mesh_.n_halfedges() * 20 +
           mesh_.n_edges() * 4 + mesh_.n_faces() * (sizeof(typename M::Normal) + 8);
}

template <class M>
std::shared_ptr<const FaceIndexArrays> MeshObject<M>::face_index_arrays() const {
    std::lock_guard lock(cache_mutex_);
    uint64_t v = version(UpdateType::Topology);
    if (face_cache_ && face_cache_->topology_version == v) return face_cache_;
    auto c = std::make_shared<FaceIndexArrays>();
    c->topology_version = v;
    c->offsets.reserve(mesh_.n_faces() + 1);
    c->indices.reserve(mesh_.n_faces() * 3);
    c->offsets.push_back(0);
    for (auto fh : mesh_.faces()) {
        for (auto vh : mesh_.fv_range(fh)) c->indices.push_back(vh.idx());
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

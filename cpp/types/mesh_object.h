#pragma once
// MeshObject<M>: a DataObject holding an OpenMesh mesh (TriMesh or PolyMesh)
// plus the per-element properties the framework needs: selection and
// feature masks stored as uint8 (so numpy can view them as bool without a
// copy), and a per-vertex source index where a reader had to duplicate
// vertices to keep the mesh manifold.
//
// A mesh read from a file starts pending (see pending_mesh.h): it keeps
// the file's arrays and builds the OpenMesh structure on the first call of
// mesh() (from any thread; the build runs once, under a lock).
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/types/load_repairs.h"
#include "openflipper/types/mesh_traits.h"

namespace of {

struct PendingMesh;

// Face-vertex index arrays in CSR form, built on demand and cached per
// topology version (for numpy, renderers, BVHs).
struct FaceIndexArrays {
    uint64_t topology_version = 0;
    std::vector<int32_t> offsets;  // n_faces + 1
    std::vector<int32_t> indices;
    bool all_triangles = true;
};

template <class M>
class MeshObject : public DataObject {
public:
    using Mesh = M;
    static const char* kTypeName;  // "TriangleMesh" / "PolyMesh"

    MeshObject();

    // A pending mesh of the arrays (validated by the caller, see
    // make_pending_mesh in mesh_build.h).
    explicit MeshObject(std::shared_ptr<PendingMesh> pending);
    ~MeshObject() override;

    Mesh& mesh() { build_if_pending(); return *mesh_; }
    const Mesh& mesh() const { build_if_pending(); return *mesh_; }
    // The mesh's storage, for numpy views: a view keeps the storage it was
    // made of alive (after a topology change it sees the old arrays).
    std::shared_ptr<const Mesh> shared_mesh() const { build_if_pending(); return mesh_; }
    // False while the mesh still holds only the file's arrays.
    bool is_built() const { return !pending_flag_.load(std::memory_order_acquire); }

    // Answered without building a pending mesh: the faces as the mesh
    // will have them (degenerate ones dropped). The vertex count is not:
    // the build may split non-manifold vertices.
    size_t n_faces() const;
    // What reading the file repaired (load_repairs.h): for a pending mesh,
    // what the reader and the faces' cleaning did (the vertices the build
    // will split are known once it ran); zero for a mesh not read from a file.
    LoadRepairs load_repairs() const;
    // Runs f on the pending arrays, under the build lock, and returns true;
    // false, without calling f, once the mesh is built.
    template <class F>
    bool with_pending(F&& f) const {
        std::lock_guard lock(build_mutex_);
        if (!pending_) return false;
        f(*pending_);
        return true;
    }

    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;  // src must be the same mesh type
    void swap_data(DataObject& other) override;        // other must be the same mesh type
    size_t data_bytes() const override;
    // Parts: changes of kind Geometry and/or Normals keep the points and
    // the vertex and face normals only.
    std::unique_ptr<DataPart> save_part(UpdateType update) const override;
    bool assign_part(const DataObject& src, UpdateType update) override;
    void swap_part(DataPart& part) override;

    // Selection masks, one byte per element (0 or 1).
    OpenMesh::VPropHandleT<uint8_t> vertex_selection() const { return v_selected_; }
    OpenMesh::EPropHandleT<uint8_t> edge_selection() const { return e_selected_; }
    OpenMesh::HPropHandleT<uint8_t> halfedge_selection() const { return h_selected_; }
    OpenMesh::FPropHandleT<uint8_t> face_selection() const { return f_selected_; }
    // Feature tags (sharp edges, corner vertices) used by smoothers and renderers.
    OpenMesh::VPropHandleT<uint8_t> vertex_feature() const { return v_feature_; }
    OpenMesh::EPropHandleT<uint8_t> edge_feature() const { return e_feature_; }
    // For a vertex a reader split off to keep the mesh manifold: 1 + the
    // index of the original vertex; 0 for every other vertex.
    OpenMesh::VPropHandleT<int> vertex_source_index() const { return v_source_; }

    // Raw pointers to the uint8 masks (for numpy views); valid until the next topology change.
    uint8_t* vertex_selection_data() { return mask_data(v_selected_, mesh().n_vertices()); }
    uint8_t* edge_selection_data() { return mask_data(e_selected_, mesh().n_edges()); }
    uint8_t* halfedge_selection_data() { return mask_data(h_selected_, mesh().n_halfedges()); }
    uint8_t* face_selection_data() { return mask_data(f_selected_, mesh().n_faces()); }

    // Whether vertex colors / face colors / normals carry data.
    bool has_vertex_colors() const { return mesh().has_vertex_colors(); }
    bool has_face_colors() const { return mesh().has_face_colors(); }

    // The cached face index arrays, rebuilt if the topology changed since.
    std::shared_ptr<const FaceIndexArrays> face_index_arrays() const;

private:
    template <class H>
    uint8_t* mask_data(H h, size_t n) {
        return n == 0 ? nullptr : mesh_->property(h).data_vector().data();
    }
    void add_properties();
    void drop_face_cache();
    void build_if_pending() const {
        if (pending_flag_.load(std::memory_order_acquire)) build_pending();
    }
    void build_pending() const;

    std::shared_ptr<Mesh> mesh_ = std::make_shared<Mesh>();
    OpenMesh::VPropHandleT<uint8_t> v_selected_, v_feature_;
    OpenMesh::EPropHandleT<uint8_t> e_selected_, e_feature_;
    OpenMesh::HPropHandleT<uint8_t> h_selected_;
    OpenMesh::FPropHandleT<uint8_t> f_selected_;
    OpenMesh::VPropHandleT<int> v_source_;
    mutable std::mutex cache_mutex_;
    mutable std::shared_ptr<const FaceIndexArrays> face_cache_;
    // The lazy build: pending_ is set (and pending_flag_ true) until the
    // first mesh() builds; builder_ lets the build itself call mesh().
    mutable std::mutex build_mutex_;
    mutable std::shared_ptr<PendingMesh> pending_;
    mutable std::atomic<bool> pending_flag_{false};
    mutable std::atomic<std::thread::id> builder_{};
    mutable LoadRepairs load_repairs_;  // set by the build, under its lock
};

using TriangleMeshObject = MeshObject<TriMesh>;
using PolyMeshObject = MeshObject<PolyMesh>;

// Specialized in mesh_object.cpp; declared before the instantiations below
// (clang rejects a specialization that follows them).
template <>
const char* MeshObject<TriMesh>::kTypeName;
template <>
const char* MeshObject<PolyMesh>::kTypeName;

extern template class MeshObject<TriMesh>;
extern template class MeshObject<PolyMesh>;

// The mesh inside obj if it is a TriangleMesh or PolyMesh, else nullptr.
TriangleMeshObject* as_triangle_mesh(DataObject* obj);
PolyMeshObject* as_poly_mesh(DataObject* obj);
const TriangleMeshObject* as_triangle_mesh(const DataObject* obj);
const PolyMeshObject* as_poly_mesh(const DataObject* obj);

// Face corners (halfedges with a face): the rows of per-corner arrays such as corner_texcoords.
template <class Mesh>
size_t n_face_corners(const Mesh& mesh) {
    size_t boundary = 0;
    for (auto h : mesh.halfedges()) boundary += mesh.is_boundary(h);
    return mesh.n_halfedges() - boundary;
}

}  // namespace of

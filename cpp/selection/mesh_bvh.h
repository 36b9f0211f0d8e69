#pragma once
// Ray casting against triangles with an Embree 3 BVH, and the per-object
// BVH cache of meshes: built on first use, rebuilt when the object's
// geometry or topology version changed since (lazy, thread-safe).
#include <cstdint>
#include <memory>
#include <vector>

#include "openflipper/selection/view_math.h"
#include "openflipper/types/mesh_object.h"

namespace of::sel {

class TriangleBvh {
public:
    struct Hit {
        int64_t triangle = -1;  // -1: no hit
        double t = 0, u = 0, v = 0;  // point = (1-u-v) p0 + u p1 + v p2
    };
    // points: 3 doubles per vertex; tris: 3 vertex indices per triangle (all < n_points).
    TriangleBvh(const double* points, size_t n_points, const uint32_t* tris, size_t n_tris);
    ~TriangleBvh();
    TriangleBvh(const TriangleBvh&) = delete;
    TriangleBvh& operator=(const TriangleBvh&) = delete;

    Hit intersect(const Ray& r, double tnear, double tfar) const;        // closest hit in [tnear, tfar]
    bool occluded(const Ray& r, double tnear, double tfar) const;        // any hit in [tnear, tfar]
    // occluded() for count <= 16 rays at once, as one Embree ray packet:
    // faster than single rays when they are coherent (neighbouring pixels).
    // hit[i] = 1 if rays[i] hits a triangle in [tnear[i], tfar[i]], else 0.
    void occluded16(const Ray* rays, const double* tnear, const double* tfar, int count, uint8_t* hit) const;
    size_t triangle_count() const { return n_tris_; }

private:
    void* scene_ = nullptr;  // RTCScene
    size_t n_tris_ = 0;
};

struct MeshBvh {
    uint64_t geometry_version = 0, topology_version = 0;
    std::vector<uint32_t> triangles;  // 3 per triangle (fans for polygons)
    std::vector<int32_t> tri_face;    // face of each triangle
    std::unique_ptr<TriangleBvh> bvh;
    double diagonal = 0;              // bounding-box diagonal (for epsilons)
};

// The BVH of a mesh, cached per object while it is held by a scene.
std::shared_ptr<const MeshBvh> mesh_bvh(const TriangleMeshObject& obj);
std::shared_ptr<const MeshBvh> mesh_bvh(const PolyMeshObject& obj);
// Builds without the cache (benchmarks, objects outside a scene).
std::shared_ptr<const MeshBvh> build_mesh_bvh(const TriangleMeshObject& obj);
std::shared_ptr<const MeshBvh> build_mesh_bvh(const PolyMeshObject& obj);

}  // namespace of::sel

#include "openflipper/selection/mesh_bvh.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"

namespace of::sel {

namespace {
RTCDevice device() {
    static RTCDevice d = [] {
        RTCDevice dev = rtcNewDevice("verbose=0");
        if (!dev) throw std::runtime_error("cannot create the Embree device");
        return dev;
    }();
    return d;
}

// Embree asserts on rays that are not finite in float: such a ray misses.
bool finite_ray(const Ray& r) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(float(r.origin[i])) || !std::isfinite(float(r.direction[i]))) return false;
    return true;
}

void fill_ray(RTCRay& ray, const Ray& r, double tnear, double tfar) {
    ray.org_x = float(r.origin[0]), ray.org_y = float(r.origin[1]), ray.org_z = float(r.origin[2]);
    ray.dir_x = float(r.direction[0]), ray.dir_y = float(r.direction[1]), ray.dir_z = float(r.direction[2]);
    ray.tnear = float(tnear);
    ray.tfar = float(tfar);
    ray.time = 0;
    ray.mask = 0xffffffffu;
    ray.id = 0;
    ray.flags = 0;
}
}  // namespace

TriangleBvh::TriangleBvh(const double* points, size_t n_points, const uint32_t* tris, size_t n_tris) : n_tris_(n_tris) {
    RTCScene scene = rtcNewScene(device());
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    // Low quality (Morton-code build): about 4x faster to build than medium
    // and its rays about 1.4x slower; a BVH is rebuilt after every geometry
    // change, and picks and lassos cast few rays per build.
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_LOW);
    if (n_tris > 0) {
        RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_LOW);  // the builder follows the geometry's quality
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), n_points));
        auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), n_tris));
        parallel_for_ranges(n_points, 65536, [&](size_t b, size_t e) {
            for (size_t i = 3 * b; i < 3 * e; ++i) v[i] = float(points[i]);
        });
        parallel_for_ranges(n_tris, 65536, [&](size_t b, size_t e) {
            for (size_t i = 3 * b; i < 3 * e; ++i) idx[i] = tris[i];
        });
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene);
    scene_ = scene;
}

TriangleBvh::~TriangleBvh() { rtcReleaseScene(static_cast<RTCScene>(scene_)); }

TriangleBvh::Hit TriangleBvh::intersect(const Ray& r, double tnear, double tfar) const {
    if (!finite_ray(r) || !(tnear <= tfar)) return {};
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    fill_ray(rh.ray, r, tnear, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(static_cast<RTCScene>(scene_), &ctx, &rh);
    Hit h;
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        h.triangle = rh.hit.primID;
        h.t = rh.ray.tfar;
        h.u = rh.hit.u;
        h.v = rh.hit.v;
    }
    return h;
}

bool TriangleBvh::occluded(const Ray& r, double tnear, double tfar) const {
    if (!finite_ray(r) || !(tnear <= tfar)) return false;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay ray;
    fill_ray(ray, r, tnear, tfar);
    rtcOccluded1(static_cast<RTCScene>(scene_), &ctx, &ray);
    return ray.tfar == -std::numeric_limits<float>::infinity();
}

void TriangleBvh::occluded16(const Ray* rays, const double* tnear, const double* tfar, int count, uint8_t* hit) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRay16 p;
    alignas(64) int valid[16];
    for (int j = 0; j < 16; ++j) {
        const int i = j < count ? j : 0;  // unused lanes repeat ray 0, masked off
        valid[j] = j < count && finite_ray(rays[i]) && tnear[i] <= tfar[i] ? -1 : 0;
        p.org_x[j] = float(rays[i].origin[0]), p.org_y[j] = float(rays[i].origin[1]), p.org_z[j] = float(rays[i].origin[2]);
        p.dir_x[j] = float(rays[i].direction[0]), p.dir_y[j] = float(rays[i].direction[1]),
        p.dir_z[j] = float(rays[i].direction[2]);
        p.tnear[j] = float(tnear[i]);
        p.tfar[j] = float(tfar[i]);
        p.time[j] = 0;
        p.mask[j] = 0xffffffffu;
        p.id[j] = 0;
        p.flags[j] = 0;
    }
    rtcOccluded16(valid, static_cast<RTCScene>(scene_), &ctx, &p);
    for (int j = 0; j < count; ++j) hit[j] = valid[j] && p.tfar[j] == -std::numeric_limits<float>::infinity();
}

namespace {
template <class Obj>
std::shared_ptr<const MeshBvh> build(const Obj& obj) {
    auto out = std::make_shared<MeshBvh>();
    out->geometry_version = obj.version(UpdateType::Geometry);
    out->topology_version = obj.version(UpdateType::Topology);
    auto fia = obj.face_index_arrays();
    size_t nf = fia->offsets.empty() ? 0 : fia->offsets.size() - 1;
    if (fia->all_triangles) {
        out->triangles.assign(fia->indices.begin(), fia->indices.end());
        out->tri_face.resize(nf);
        for (size_t f = 0; f < nf; ++f) out->tri_face[f] = int32_t(f);
    } else {
        for (size_t f = 0; f < nf; ++f) {
            int32_t b = fia->offsets[f], e = fia->offsets[f + 1];
            for (int32_t k = b + 1; k + 1 < e; ++k) {
                out->triangles.insert(out->triangles.end(), {uint32_t(fia->indices[size_t(b)]),
                                                             uint32_t(fia->indices[size_t(k)]),
                                                             uint32_t(fia->indices[size_t(k) + 1])});
                out->tri_face.push_back(int32_t(f));
            }
        }
    }
    const auto& m = obj.mesh();
    const double* pts = m.n_vertices() ? m.points()[0].data() : nullptr;
    auto bb = obj.bounding_box();
    if (bb.valid)
        out->diagonal = std::sqrt((bb.max[0] - bb.min[0]) * (bb.max[0] - bb.min[0]) +
                                  (bb.max[1] - bb.min[1]) * (bb.max[1] - bb.min[1]) +
                                  (bb.max[2] - bb.min[2]) * (bb.max[2] - bb.min[2]));
    out->bvh = std::make_unique<TriangleBvh>(pts, m.n_vertices(), out->triangles.data(), out->tri_face.size());
    return out;
}

struct CacheEntry {
    std::weak_ptr<DataObject> owner;
    std::shared_ptr<const MeshBvh> bvh;
};
// Leaked on purpose: no Embree calls from static destructors at exit.
std::mutex& cache_mutex = *new std::mutex;
std::map<const DataObject*, CacheEntry>& cache = *new std::map<const DataObject*, CacheEntry>;

template <class Obj>
std::shared_ptr<const MeshBvh> cached(const Obj& obj) {
    std::shared_ptr<DataObject> owner;
    if (obj.scene() && obj.scene()->contains(obj.id())) owner = obj.scene()->shared(obj.id());
    if (!owner || owner.get() != &obj) return build(obj);
    std::lock_guard lock(cache_mutex);
    for (auto it = cache.begin(); it != cache.end();)
        it = it->second.owner.expired() ? cache.erase(it) : std::next(it);
    auto& e = cache[&obj];
    if (e.owner.lock() != owner || !e.bvh || e.bvh->geometry_version != obj.version(UpdateType::Geometry) ||
        e.bvh->topology_version != obj.version(UpdateType::Topology)) {
        e.owner = owner;
        e.bvh = build(obj);
    }
    return e.bvh;
}
}  // namespace

std::shared_ptr<const MeshBvh> mesh_bvh(const TriangleMeshObject& obj) { return cached(obj); }
std::shared_ptr<const MeshBvh> mesh_bvh(const PolyMeshObject& obj) { return cached(obj); }
std::shared_ptr<const MeshBvh> build_mesh_bvh(const TriangleMeshObject& obj) { return build(obj); }
std::shared_ptr<const MeshBvh> build_mesh_bvh(const PolyMeshObject& obj) { return build(obj); }

}  // namespace of::sel

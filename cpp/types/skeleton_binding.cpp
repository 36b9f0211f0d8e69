#include "openflipper/types/skeleton_binding.h"

#include <algorithm>

#include "openflipper/core/errors.h"
#include "openflipper/types/mesh_normals.h"
#include "openflipper/types/mesh_object.h"
#include "openflipper/types/skeleton_pose.h"
#include "openflipper/types/skinning.h"

namespace of {

namespace {

// Calls fn(MeshObject&) for a TriangleMesh or PolyMesh; false for other types.
template <class Obj, class F>
bool visit_mesh(Obj& o, F&& fn) {
    if (auto* t = as_triangle_mesh(&o)) {
        fn(*t);
        return true;
    }
    if (auto* p = as_poly_mesh(&o)) {
        fn(*p);
        return true;
    }
    return false;
}

size_t vertex_count(const DataObject& o) {
    size_t n = 0;
    visit_mesh(o, [&](auto& m) { n = m.mesh().n_vertices(); });
    return n;
}

}  // namespace

std::vector<double> mesh_points(const DataObject& mesh) {
    std::vector<double> out;
    const bool is_mesh = visit_mesh(mesh, [&](auto& m) {
        const auto& om = m.mesh();
        const double* p = om.n_vertices() ? om.points()[0].data() : nullptr;
        out.assign(p, p + 3 * om.n_vertices());
    });
    if (!is_mesh) throw InvalidInput("skeleton: only a TriangleMesh or PolyMesh can be skinned, got a " + mesh.type_name());
    return out;
}

SkinBinding make_binding(const SkeletonObject& s, const DataObject& mesh, SkinWeights weights, SkinningMethod method) {
    SkinBinding b;
    b.rest_points = std::make_shared<const std::vector<double>>(mesh_points(mesh));
    if (weights.n_vertices() != b.n_vertices())
        throw InvalidInput("skeleton: the weights are for " + std::to_string(weights.n_vertices()) + " vertices, mesh '" +
                           mesh.name() + "' has " + std::to_string(b.n_vertices()));
    for (int32_t j : weights.joints)
        if (j < 0 || size_t(j) >= s.n_joints())
            throw InvalidInput("skeleton: the weights name joint " + std::to_string(j) + ", skeleton '" + s.name() + "' has " +
                               std::to_string(s.n_joints()));
    b.mesh = mesh.id();
    b.method = method;
    b.influences = weights.influences;
    b.joints = std::make_shared<const std::vector<int32_t>>(std::move(weights.joints));
    b.weights = std::make_shared<const std::vector<double>>(std::move(weights.weights));
    b.bind = std::make_shared<const std::vector<double>>(current_transforms(s));
    return b;
}

void check_bindings(const Scene& scene, const SkeletonObject& s) {
    for (const SkinBinding& b : s.bindings()) {
        if (!scene.contains(b.mesh)) continue;
        const DataObject& o = scene.object(b.mesh);
        if (vertex_count(o) != b.n_vertices())
            throw InvalidInput("skeleton '" + s.name() + "': bound mesh '" + o.name() + "' (id " + std::to_string(b.mesh) +
                               ") now has " + std::to_string(vertex_count(o)) + " vertices, it was bound with " +
                               std::to_string(b.n_vertices()) + "; detach and attach it again");
    }
}

void pose_bound_meshes(Scene& scene, const SkeletonObject& s) {
    if (s.bindings().empty()) return;
    check_bindings(scene, s);
    const std::vector<double> pose = current_transforms(s);
    for (const SkinBinding& b : s.bindings()) {
        if (!scene.contains(b.mesh)) continue;
        const std::vector<double> skin = skinning_matrices(pose.data(), b.bind->data(), s.n_joints());
        {
            auto one_change = scene.backups().lock_changes(b.mesh);
            visit_mesh(scene.object(b.mesh), [&](auto& m) {
                auto& om = m.mesh();
                if (om.n_vertices() == 0) return;
                double* out = const_cast<double*>(om.points()[0].data());
                // At the bind pose the skin is the identity: the rest points exactly, not the blend's rounding, and
                // a mesh already there keeps its normals (undo and redo of attach/detach must be bit for bit).
                const bool at_bind = pose == *b.bind;
                if (at_bind && std::equal(b.rest_points->begin(), b.rest_points->end(), out)) return;
                if (at_bind)
                    std::copy(b.rest_points->begin(), b.rest_points->end(), out);
                else if (b.method == SkinningMethod::Linear)
                    linear_blend_skinning(b.rest_points->data(), b.n_vertices(), b.joints->data(), b.weights->data(),
                                          b.influences, skin.data(), out);
                else
                    dual_quaternion_skinning(b.rest_points->data(), b.n_vertices(), b.joints->data(), b.weights->data(),
                                             b.influences, skin.data(), s.n_joints(), out);
                update_normals_parallel(om);
            });
        }
        scene.updated(b.mesh, UpdateType::Geometry);
    }
}

void follow_pose(Scene& scene, SkeletonObject& s) {
    if (s.follow.scene == &scene && !s.follow.token.expired()) return;
    auto token = std::make_shared<const int>(0);
    const ObjectId id = s.id();
    Scene* sc = &scene;
    scene.events().subscribe<ObjectUpdated>([sc, id, token](const ObjectUpdated& e) {
        if (e.id != id || !touches(e.type, UpdateType::Geometry) || !sc->contains(id)) return;
        if (const auto* skel = as_skeleton(&sc->object(id))) pose_bound_meshes(*sc, *skel);
    });
    s.follow = {&scene, token};
}

}  // namespace of

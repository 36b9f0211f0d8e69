#pragma once
// Meshes skinned to a skeleton, in a scene: binding a TriangleMesh or
// PolyMesh to a Skeleton (its current points become the bind pose, the
// skeleton's current pose the bind transforms), and making the bound
// meshes' points follow the pose.
//
// Following is by event: follow_pose subscribes to the scene's
// ObjectUpdated events, and every Geometry update of the skeleton (a new
// frame, playback, an undo, a write to its channels announced with
// update(Update.GEOMETRY)) re-poses its bound meshes: their points are set
// by the skeleton (LBS or dual quaternions), their normals recomputed, and
// each announces Geometry. So a mesh's pose is not a step of its own undo
// history: undoing the skeleton's pose change moves the mesh back too.
#include "openflipper/core/scene.h"
#include "openflipper/types/skeleton.h"
#include "openflipper/types/skin_weights.h"

namespace of {

// A copy of a TriangleMesh's or PolyMesh's points (n * 3); throws
// InvalidInput for other types.
std::vector<double> mesh_points(const DataObject& mesh);

// A binding of mesh (a TriangleMesh or PolyMesh whose vertex count matches
// the weights) to s's current pose. Throws InvalidInput naming what does
// not fit.
SkinBinding make_binding(const SkeletonObject& s, const DataObject& mesh, SkinWeights weights, SkinningMethod method);

// Throws InvalidInput when a bound mesh still in the scene no longer has
// the vertex count it was bound with (a topology change since), naming it.
void check_bindings(const Scene& scene, const SkeletonObject& s);

// Sets the points of s's bound meshes (those still in the scene) to s's
// current pose, recomputes their normals and announces Geometry on each.
void pose_bound_meshes(Scene& scene, const SkeletonObject& s);

// Makes s's bound meshes follow its Geometry updates in scene from now on
// (once per scene; s must be in it).
void follow_pose(Scene& scene, SkeletonObject& s);

}  // namespace of

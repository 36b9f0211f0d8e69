// type_skeleton: registers the Skeleton data type (joint hierarchy, named
// animations, pose, skinned meshes) with its hooks: create, info,
// encode/decode, the arrays Python writes through views, its own draw modes
// "bone_octahedra", "joint_spheres" and "bone_lines" (registered through
// register_draw_mode), the scene-graph node (SkeletonNode), GPU geometry and
// the selector (joints and bones). Interfaces: Type, Selection. Batch: yes.
#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/scenegraph/node_factory.h"
#include "openflipper/types/skeleton_codec.h"
#include "skeleton_gpu.h"
#include "skeleton_node.h"
#include "skeleton_selector.h"

namespace {

using namespace of;

// The skeleton in o (const or not); throws for other types.
template <class Obj>
auto& skeleton(Obj& o) {
    auto* s = as_skeleton(&o);
    if (!s) throw InvalidInput("Skeleton hook called with a " + o.type_name());
    return *s;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Skeletons with named animations (BVH), posed by forward kinematics, skinning meshes";
    ctx.info().interfaces = {"Type", "Selection"};
    TypeInfo t;
    t.name = SkeletonObject::kTypeName;
    t.description = "joint hierarchy with named animations and skinned meshes";
    t.hooks.create = [] { return std::make_unique<SkeletonObject>(); };
    t.hooks.info = [](const DataObject& o) { return skeleton_info(skeleton(o)); };
    t.hooks.encode = [](const DataObject& o) { return encode_skeleton(skeleton(o)); };
    t.hooks.decode = [](const EncodedObject& e) -> std::unique_ptr<DataObject> { return decode_skeleton(e); };
    t.hooks.arrays = [](DataObject& o) { return skeleton_arrays(skeleton(o)); };
    t.hooks.assign_array = [](DataObject& o, const std::string& name, const NdArray& a) {
        assign_skeleton_array(skeleton(o), name, a);
    };
    bone_octahedra_mode();  // registers the type's own draw modes before they are named
    joint_spheres_mode();
    bone_lines_mode();
    t.hooks.draw_modes = {"bone_octahedra", "joint_spheres", "bone_lines"};
    t.hooks.node = node_factory<SkeletonNode>();
    t.hooks.gpu = skeleton_gpu();
    t.hooks.selector = skeleton_selector();
    ctx.add_type(std::move(t));
}

}  // namespace

OF_PLUGIN(init)

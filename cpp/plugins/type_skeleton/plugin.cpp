// type_skeleton: registers the Skeleton data type (joint hierarchy, named
// animations, pose, skinned meshes) with its hooks: create, info,
// encode/decode, the arrays Python writes through views, draw modes.
// Interfaces: Type. Batch: yes.
#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/types/skeleton_codec.h"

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
    ctx.info().interfaces = {"Type"};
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
    t.hooks.draw_modes = {"bone_lines", "bone_octahedra", "joint_spheres"};
    ctx.add_type(std::move(t));
}

}  // namespace

OF_PLUGIN(init)

// skeleton: operations on skeletons and skeletal animation, each a
// registered function (so logged and undoable): posing (set_frame,
// set_time, set_rest), skinning meshes (attach, detach), animations
// (add_animation, remove_animation, retarget). Interfaces: Algorithm.
// Batch: yes.
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/skeleton.h"
#include "openflipper/types/skeleton_binding.h"
#include "openflipper/types/skeleton_pose.h"
#include "openflipper/types/skeleton_retarget.h"

namespace {

using namespace of;

SkeletonObject& skeleton_arg(FunctionCall& c, const std::string& param = "skeleton") {
    return *as_skeleton(&c.get_object(param));  // the registry checked the type
}

// The array's elements as T (any numeric dtype), with its shape checked.
template <class T>
std::vector<T> elements(const NdArray& a, const std::string& what, size_t rows, size_t cols) {
    if (a.shape.size() != 2 || size_t(a.shape[0]) != rows || (cols && size_t(a.shape[1]) != cols))
        throw InvalidInput(what + " must have shape (" + std::to_string(rows) + ", " + (cols ? std::to_string(cols) : "k") +
                           "), got " + a.describe());
    if (a.dtype == DType::Bool) throw InvalidInput(what + " must be numbers, got a bool array");
    return a.converted<T>();
}

// The animation a call names, or the pose's, or the first; throws if there is none.
std::string animation_arg(FunctionCall& c, const SkeletonObject& s, const std::string& fn) {
    std::string name = c.has("animation") ? c.get_string("animation") : "";
    if (name.empty()) name = s.pose().animation;
    if (name.empty() && !s.animations().empty()) name = s.animations().front().first;
    if (name.empty()) throw InvalidInput(fn + ": skeleton '" + s.name() + "' has no animation");
    s.require_animation(name);
    return name;
}

// Changes the pose through the undo history; the bound meshes follow (skeleton_binding.h).
Value change_pose(FunctionCall& c, SkeletonObject& s, const std::string& fn, SkeletonPose pose) {
    check_bindings(c.scene, s);
    if (!s.bindings().empty()) follow_pose(c.scene, s);
    c.scene.backups().apply(s, fn, UpdateType::Geometry, [&](DataObject& work) { as_skeleton(&work)->set_pose(pose); });
    return ObjectRef{s.id()};
}

Value set_frame(FunctionCall& c) {
    SkeletonObject& s = skeleton_arg(c);
    const std::string name = animation_arg(c, s, "skeleton.set_frame");
    return change_pose(c, s, "skeleton.set_frame", {name, c.get_double("frame")});
}

Value set_time(FunctionCall& c) {
    SkeletonObject& s = skeleton_arg(c);
    const std::string name = animation_arg(c, s, "skeleton.set_time");
    return change_pose(c, s, "skeleton.set_time", {name, c.get_double("time") / s.require_animation(name).frame_time});
}

Value set_rest(FunctionCall& c) { return change_pose(c, skeleton_arg(c), "skeleton.set_rest", {}); }

SkinningMethod method_arg(FunctionCall& c) {
    return c.get_string("method") == "dual_quaternion" ? SkinningMethod::DualQuaternion : SkinningMethod::Linear;
}

Value attach(FunctionCall& c) {
    const std::string fn = "skeleton.attach";
    DataObject& mesh = c.get_object("mesh");
    SkeletonObject& s = skeleton_arg(c);
    for (ObjectId id : c.scene.ids())
        if (auto* other = as_skeleton(&c.scene.object(id)); other && other != &s && other->binding_of(mesh.id()))
            throw InvalidInput(fn + ": mesh '" + mesh.name() + "' is bound to skeleton '" + other->name() + "'; detach it first");
    const std::vector<double> points = mesh_points(mesh);
    const size_t n = points.size() / 3;
    SkinWeights weights;
    if (c.has("joints")) {
        if (!c.has("weights")) throw InvalidInput(fn + ": joints needs weights of the same shape");
        const NdArray& j = std::get<NdArray>(c.args.at("joints"));
        const size_t k = j.shape.size() == 2 ? size_t(j.shape[1]) : 0;
        const auto ji = elements<int64_t>(j, fn + ": joints", n, 0);
        const auto w = elements<double>(std::get<NdArray>(c.args.at("weights")), fn + ": weights", n, k);
        weights = weights_from_sparse(ji.data(), w.data(), n, k, s.n_joints());
    } else if (c.has("weights")) {
        const auto w = elements<double>(std::get<NdArray>(c.args.at("weights")), fn + ": weights (dense)", n, s.n_joints());
        weights = weights_from_dense(w.data(), n, s.n_joints());
    } else {
        weights = compute_skin_weights(s, current_transforms(s).data(), points.data(), n, size_t(c.get_int("influences")),
                                       c.get_double("falloff"));
    }
    SkinBinding binding = make_binding(s, mesh, std::move(weights), method_arg(c));
    c.scene.backups().apply(s, fn, UpdateType::None, [&](DataObject& work) {
        auto& b = as_skeleton(&work)->bindings();
        std::erase_if(b, [&](const SkinBinding& x) { return x.mesh == mesh.id(); });
        b.push_back(binding);
    });
    follow_pose(c.scene, s);
    return ObjectRef{mesh.id()};
}

Value detach(FunctionCall& c) {
    DataObject& mesh = c.get_object("mesh");
    SkeletonObject& s = skeleton_arg(c);
    if (!s.binding_of(mesh.id()))
        throw InvalidInput("skeleton.detach: mesh '" + mesh.name() + "' is not bound to skeleton '" + s.name() + "'");
    c.scene.backups().apply(s, "skeleton.detach", UpdateType::None, [&](DataObject& work) {
        std::erase_if(as_skeleton(&work)->bindings(), [&](const SkinBinding& x) { return x.mesh == mesh.id(); });
    });
    return ObjectRef{mesh.id()};
}

Value add_animation(FunctionCall& c) {
    SkeletonObject& s = skeleton_arg(c);
    const NdArray& a = std::get<NdArray>(c.args.at("frames"));
    const size_t rows = a.shape.empty() ? 0 : size_t(a.shape[0]);
    Animation anim(c.get_double("frame_time"), elements<double>(a, "skeleton.add_animation: frames", rows, s.n_channels()));
    const std::string name = c.get_string("animation");
    c.scene.backups().apply(s, "skeleton.add_animation", UpdateType::Geometry,
                            [&](DataObject& work) { as_skeleton(&work)->set_animation(name, anim); });
    return ObjectRef{s.id()};
}

Value remove_animation(FunctionCall& c) {
    SkeletonObject& s = skeleton_arg(c);
    const std::string name = c.get_string("animation");
    s.require_animation(name);
    c.scene.backups().apply(s, "skeleton.remove_animation", UpdateType::Geometry,
                            [&](DataObject& work) { as_skeleton(&work)->remove_animation(name); });
    return ObjectRef{s.id()};
}

Value retarget_fn(FunctionCall& c) {
    const SkeletonObject& source = skeleton_arg(c, "source");
    SkeletonObject& target = skeleton_arg(c, "target");
    const std::string name = animation_arg(c, source, "skeleton.retarget");
    RetargetOptions o;
    if (c.has("joint_map"))
        for (auto& [from, to] : std::get<ValueDict>(c.args.at("joint_map"))) {
            if (!std::holds_alternative<std::string>(to))
                throw InvalidInput("skeleton.retarget: joint_map['" + from + "'] must be a joint name (str)");
            o.joint_map[from] = std::get<std::string>(to);
        }
    if (c.has("scale")) o.scale = c.get_double("scale");
    Animation a = retarget(source, name, target, o);
    const std::string as = c.has("result_name") && !c.get_string("result_name").empty() ? c.get_string("result_name") : name;
    c.scene.backups().apply(target, "skeleton.retarget", UpdateType::Geometry,
                            [&](DataObject& work) { as_skeleton(&work)->set_animation(as, a); });
    return ObjectRef{target.id()};
}

ParamSpec skeleton_param(const std::string& name = "skeleton", const std::string& doc = "the skeleton") {
    return required_param(name, ValueType::Object, doc).of_type(SkeletonObject::kTypeName);
}

ParamSpec animation_param() {
    return param("animation", ValueType::String, "animation name (default: the one shown, else the first)", std::string());
}

void add(PluginContext& ctx, const std::string& name, const std::string& doc, std::vector<ParamSpec> params,
         Value (*fn)(FunctionCall&)) {
    FunctionSpec f;
    f.plugin = "skeleton";
    f.name = name;
    f.doc = doc;
    f.params = std::move(params);
    f.fn = fn;
    ctx.add_function(std::move(f));
}

void init(PluginContext& ctx) {
    ctx.info().description = "Skeletal animation: posing, skinning (LBS, dual quaternions), retargeting";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    add(ctx, "set_frame",
        "Shows frame `frame` of an animation (fractional frames interpolate: translations linearly, rotations by "
        "slerp); bound meshes follow. Undoable.",
        {skeleton_param(), required_param("frame", ValueType::Double, "frame index, may be fractional").at_least(0),
         animation_param()},
        set_frame);
    add(ctx, "set_time", "Shows an animation at `time` seconds (frame = time / frame_time, interpolated). Undoable.",
        {skeleton_param(), required_param("time", ValueType::Double, "seconds from the first frame").at_least(0),
         animation_param()},
        set_time);
    add(ctx, "set_rest", "Shows the rest pose (the hierarchy's offsets, no rotation). Undoable.", {skeleton_param()}, set_rest);
    add(ctx, "attach",
        "Skins a mesh to the skeleton: its current points become the bind pose of the skeleton's current pose, and "
        "from then on its points follow the pose. Weights: `weights` (n, n_joints) dense, or `joints` and `weights` "
        "(n, k); by default computed from the distances to the bones (see skin_weights.h: each joint's bones, a "
        "Gaussian falloff relative to the nearest bone's distance, the `influences` nearest joints). Undoable.",
        {required_param("mesh", ValueType::Object, "TriangleMesh or PolyMesh to skin"), skeleton_param(),
         param("weights", ValueType::Array, "(n, n_joints) weights, or (n, k) with `joints`"),
         param("joints", ValueType::Array, "(n, k) joint indices for (n, k) `weights`"),
         param("method", ValueType::String, "linear blend or dual-quaternion skinning", std::string("linear"))
             .one_of({"linear", "dual_quaternion"}),
         param("influences", ValueType::Int, "computed weights: joints per vertex", int64_t(4)).range(1, 64),
         param("falloff", ValueType::Double, "computed weights: blend width relative to the distance from the bones", 1.0)
             .range(1e-6, 1e6)},
        attach);
    add(ctx, "detach", "Unbinds a mesh from the skeleton; it keeps its current points. Undoable.",
        {required_param("mesh", ValueType::Object, "a bound mesh"), skeleton_param()}, detach);
    add(ctx, "add_animation", "Adds (or replaces) an animation: (frames, n_channels) channel values. Undoable.",
        {skeleton_param(), required_param("animation", ValueType::String, "animation name"),
         required_param("frames", ValueType::Array, "(frames, n_channels) values, degrees for rotations"),
         param("frame_time", ValueType::Double, "seconds per frame", 1.0 / 30.0).range(1e-9, 1e9)},
        add_animation);
    add(ctx, "remove_animation", "Removes an animation (a skeleton showing it goes to the rest pose). Undoable.",
        {skeleton_param(), required_param("animation", ValueType::String, "animation name")}, remove_animation);
    add(ctx, "retarget",
        "Plays an animation of `source` on `target` (same topology): joints by name through `joint_map` "
        "{source name: target name}, local rotations carried over (re-expressed in the target's rotation order), "
        "translations scaled by `scale` (default: the ratio of the skeletons' summed bone lengths). Adds it to "
        "target as `result_name` (default: the animation's name). Undoable.",
        {skeleton_param("source", "skeleton the animation was recorded on"),
         skeleton_param("target", "skeleton that gets the animation"), animation_param(),
         param("joint_map", ValueType::Dict, "source joint name -> target joint name (others keep their names)"),
         param("result_name", ValueType::String, "name of the new animation", std::string()),
         param("scale", ValueType::Double, "factor for translations")},
        retarget_fn);
}

}  // namespace

OF_PLUGIN(init)

// Bindings of cpp/types skeletons: Skeleton (hierarchy, numpy views of rest
// offsets and channel arrays, poses computed on demand), its animations as
// a mapping of Animation handles, and the skinning kernels.
#include <cmath>
#include <optional>

#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/mask_values.h"
#include "openflipper/core/recorder.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/skeleton.h"
#include "openflipper/types/skeleton_binding.h"
#include "openflipper/types/skeleton_codec.h"
#include "openflipper/types/skeleton_pose.h"
#include "openflipper/types/skinning.h"

namespace of::py_bind {

namespace {

using Skel = SkeletonObject;
using SkelPtr = std::shared_ptr<Skel>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;

// An owner for a numpy view that keeps a shared buffer alive.
template <class T>
py::capsule keep(std::shared_ptr<T> storage) {
    return py::capsule(new std::shared_ptr<T>(std::move(storage)), [](void* p) { delete static_cast<std::shared_ptr<T>*>(p); });
}

py::array_t<double> transforms_array(const std::vector<double>& t, size_t joints) {
    py::array_t<double> a({py::ssize_t(joints), py::ssize_t(4), py::ssize_t(4)});
    std::copy(t.begin(), t.end(), a.mutable_data());
    return a;
}

// An animation of a skeleton, by name (the handle outlives renames: it looks the name up each time).
struct AnimationRef {
    SkelPtr skel;
    std::string name;
    const Animation& get() const { return alive(*skel).require_animation(name); }
};

// The animations of a skeleton, as a mapping.
struct Animations {
    SkelPtr skel;
};

// Frame for a pose() call: frame or time (seconds) of an animation, else the pose shown.
SkeletonPose requested_pose(const Skel& s, py::object frame, py::object time, py::object animation) {
    SkeletonPose p = s.pose();
    if (!animation.is_none()) p.animation = animation.cast<std::string>();
    if (frame.is_none() && time.is_none()) {
        if (!animation.is_none() && p.animation != s.pose().animation) p.frame = 0;
        return p;
    }
    if (!frame.is_none() && !time.is_none()) throw py::value_error("give frame or time, not both");
    if (p.animation.empty()) {
        if (s.animations().empty()) throw py::value_error("skeleton '" + s.name() + "' has no animation to take a frame of");
        p.animation = s.animations().front().first;
    }
    const Animation& a = s.require_animation(p.animation);
    const double f = frame.is_none() ? time.cast<double>() / a.frame_time : frame.cast<double>();
    const double last = std::max(0.0, double(a.n_frames(s.n_channels())) - 1);
    if (!(f >= 0 && f <= last))
        throw py::index_error("frame " + std::to_string(f) + " is outside animation '" + p.animation + "' (0 to " +
                              std::to_string(int64_t(last)) + ")");
    p.frame = f;
    return p;
}

std::vector<double> pose_of(const Skel& s, const SkeletonPose& p) {
    std::vector<double> out(16 * s.n_joints());
    if (p.animation.empty()) pose_row(s, nullptr, out.data());
    else pose_at_frame(s, s.require_animation(p.animation), p.frame, out.data());
    return out;
}

std::vector<Joint> joints_from_python(const std::vector<std::string>& names, IntArray parents, DoubleArray offsets,
                                      py::object channels, py::object end_sites) {
    const size_t n = names.size();
    if (parents.ndim() != 1 || size_t(parents.shape(0)) != n) throw py::value_error("parents must have shape (" + std::to_string(n) + ",)");
    if (offsets.ndim() != 2 || size_t(offsets.shape(0)) != n || offsets.shape(1) != 3)
        throw py::value_error("offsets must have shape (" + std::to_string(n) + ", 3)");
    std::vector<Joint> joints(n);
    for (size_t j = 0; j < n; ++j) {
        joints[j].name = names[j];
        joints[j].parent = int(parents.at(py::ssize_t(j)));
        for (int k = 0; k < 3; ++k) joints[j].offset[size_t(k)] = offsets.at(py::ssize_t(j), k);
        std::vector<std::string> ch;
        if (channels.is_none()) {
            if (joints[j].parent < 0) ch = {"Xposition", "Yposition", "Zposition"};
            ch.insert(ch.end(), {"Zrotation", "Xrotation", "Yrotation"});
        } else {
            ch = channels.cast<std::vector<std::vector<std::string>>>().at(j);
        }
        for (auto& name : ch) {
            auto c = parse_channel(name);
            if (!c) throw py::value_error("joint '" + names[j] + "': unknown channel '" + name + "' (Xposition ... Zrotation)");
            joints[j].channels.push_back(*c);
        }
    }
    if (!channels.is_none() && channels.cast<py::sequence>().size() != n)
        throw py::value_error("channels must list " + std::to_string(n) + " joints' channels");
    if (!end_sites.is_none()) {
        DoubleArray e = end_sites;
        if (e.ndim() != 2 || size_t(e.shape(0)) != n || e.shape(1) != 3)
            throw py::value_error("end_sites must have shape (" + std::to_string(n) + ", 3) (NaN rows: none)");
        for (size_t j = 0; j < n; ++j)
            if (!std::isnan(e.at(py::ssize_t(j), 0))) joints[j].end_site = std::array<double, 3>{e.at(py::ssize_t(j), 0), e.at(py::ssize_t(j), 1), e.at(py::ssize_t(j), 2)};
    }
    return joints;
}

void bind_animation(py::module_& m) {
    py::class_<AnimationRef>(m, "Animation", "One named animation of a Skeleton: frames x channels values.")
        .def_property_readonly("name", [](const AnimationRef& a) { return a.name; })
        .def_property_readonly(
            "frames",
            [](const AnimationRef& a) {
                a.get();  // raises for a removed animation, naming the animations there are
                Animation* anim = a.skel->animation(a.name);
                const size_t c = a.skel->n_channels();
                return view(anim->values().data(), {py::ssize_t(anim->n_frames(c)), py::ssize_t(c)},
                            watched_owner(a.skel, animation_slot(a.name), anim->storage()));
            },
            "Writable (n_frames, n_channels) float64 view of the channel values (degrees for rotations; no copy; writes are "
            "recorded). Announce writes with skel.update(Update.GEOMETRY); replacing the animation gives it a new array.")
        .def_property_readonly("frame_time", [](const AnimationRef& a) { return a.get().frame_time; }, "Seconds per frame.")
        .def_property_readonly("fps", [](const AnimationRef& a) { return 1.0 / a.get().frame_time; }, "Frames per second.")
        .def_property_readonly("n_frames", [](const AnimationRef& a) { return a.get().n_frames(a.skel->n_channels()); })
        .def_property_readonly(
            "duration", [](const AnimationRef& a) { return double(a.get().n_frames(a.skel->n_channels())) * a.get().frame_time; },
            "n_frames * frame_time, in seconds.")
        .def_property_readonly(
            "transforms",
            [](const AnimationRef& a) {
                std::shared_ptr<const TransformBuffer> t;
                {
                    py::gil_scoped_release nogil;
                    t = alive(*a.skel).frame_transforms(a.name);
                }
                const size_t joints = a.skel->n_joints(), frames = joints ? t->size() / (16 * joints) : 0;
                return view(const_cast<double*>(t->data()), {py::ssize_t(frames), py::ssize_t(joints), 4, 4}, keep(t), false);
            },
            "Read-only (n_frames, n_joints, 4, 4) world transforms of every frame (row-major matrices: "
            "T[f, j, :3, 3] is joint j's position), computed in parallel on first use and cached until the data changes.")
        .def("__repr__", [](const AnimationRef& a) {
            const Animation& x = a.get();
            return "<Animation '" + a.name + "' " + std::to_string(x.n_frames(a.skel->n_channels())) + " frames @ " +
                   std::to_string(1.0 / x.frame_time) + " fps>";
        });

    py::class_<Animations>(m, "Animations", "The animations of a Skeleton by name (a read-only mapping).")
        .def("__getitem__",
             [](const Animations& a, const std::string& name) {
                 if (!alive(*a.skel).animation(name)) {
                     try {
                         a.skel->require_animation(name);
                     } catch (const InvalidInput& e) {
                         throw py::key_error(e.what());
                     }
                 }
                 return AnimationRef{a.skel, name};
             })
        .def("__contains__", [](const Animations& a, const std::string& name) { return alive(*a.skel).animation(name) != nullptr; })
        .def("__len__", [](const Animations& a) { return alive(*a.skel).animations().size(); })
        .def("keys", [](const Animations& a) {
            std::vector<std::string> out;
            for (auto& [name, _] : alive(*a.skel).animations()) out.push_back(name);
            return out;
        })
        .def("__iter__", [](const Animations& a) {
            py::list names;
            for (auto& [name, _] : alive(*a.skel).animations()) names.append(name);
            return names.attr("__iter__")();
        })
        .def("__repr__", [](const Animations& a) {
            std::string s;
            for (auto& [name, _] : alive(*a.skel).animations()) s += (s.empty() ? "'" : ", '") + name + "'";
            return "<Animations " + (s.empty() ? std::string("(none)") : s) + ">";
        });
}

// skel.selection: the joint and bone masks.
struct SkeletonSelection {
    SkelPtr skel;
};

// A writable view of one of them ("joints" or "bones"), watched for writes.
py::array mask_view(const SkelPtr& s, const std::string& part) {
    auto& o = alive(*s);
    const bool joints = part == "joints";
    std::vector<uint8_t>& m = joints ? o.joint_selection : o.bone_selection;
    m.resize(joints ? o.n_joints() : o.n_bones(), 0);
    return bool_view(m.data(), py::ssize_t(m.size()), watched_owner(s, "selection." + part, s));
}

void set_mask(const SkelPtr& s, const std::string& part, py::array values) {
    auto& o = alive(*s);
    const size_t n = part == "joints" ? o.n_joints() : o.n_bones();
    set_array(o, "selection." + part, mask_values(values, n, "selection." + part));  // recorded as the mask itself
}

void bind_selection_masks(py::module_& m) {
    py::class_<SkeletonSelection>(m, "SkeletonSelection", "Joint and bone selection masks of a skeleton (writable numpy bool views).")
        .def_property(
            "joints", [](SkeletonSelection& s) { return mask_view(s.skel, "joints"); },
            [](SkeletonSelection& s, py::array v) { set_mask(s.skel, "joints", v); },
            "Writable (n_joints,) bool view of the joint selection; writes through it and assigned masks are recorded.")
        .def_property(
            "bones", [](SkeletonSelection& s) { return mask_view(s.skel, "bones"); },
            [](SkeletonSelection& s, py::array v) { set_mask(s.skel, "bones", v); },
            "Writable (n_bones,) bool view of the bone selection (bone b joins bones[b]); recorded like the joints'.");
}

}  // namespace

void bind_skeleton(py::module_& m) {
    bind_animation(m);
    bind_selection_masks(m);
    py::class_<Skel, DataObject, SkelPtr>(m, "Skeleton",
                                          "A joint hierarchy with named animations; poses by forward kinematics (BVH conventions: "
                                          "local = T(offset + positions) R(rotations in channel order), degrees).")
        .def(py::init<>())
        .def_static(
            "from_joints",
            [](const std::vector<std::string>& names, IntArray parents, DoubleArray offsets, py::object channels,
               py::object end_sites) {
                auto s = std::make_shared<Skel>();
                s->set_joints(joints_from_python(names, parents, offsets, channels, end_sites));
                return s;
            },
            py::arg("names"), py::arg("parents"), py::arg("offsets"), py::arg("channels") = py::none(),
            py::arg("end_sites") = py::none(),
            "Builds a skeleton: joint names, parents (parents before children, -1 for a root), (n, 3) rest offsets, "
            "per joint a list of channel names (default: roots Xposition Yposition Zposition Zrotation Xrotation "
            "Yrotation, others Zrotation Xrotation Yrotation), optional (n, 3) end-site offsets (NaN rows: none). "
            "Add animations with scene.plugins.skeleton.add_animation.")
        .def_property_readonly("n_joints", [](Skel& s) { return alive(s).n_joints(); })
        .def_property_readonly("n_channels", [](Skel& s) { return alive(s).n_channels(); }, "Values per motion row.")
        .def_property_readonly("joint_names", [](Skel& s) { return alive(s).joint_names(); })
        .def("joint_index", [](Skel& s, const std::string& name) {
            const int j = alive(s).joint_index(name);
            if (j < 0) throw py::key_error("no joint named '" + name + "'");
            return j;
        }, py::arg("name"), "Index of the (first) joint of this name; KeyError if there is none.")
        .def_property_readonly(
            "parents",
            [](Skel& s) {
                py::array_t<int32_t> a(py::ssize_t(alive(s).n_joints()));
                std::copy_n(s.parents_data(), s.n_joints(), a.mutable_data());
                py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
                return a;
            },
            "Read-only (n_joints,) int32: each joint's parent, -1 for a root (parents come first).")
        .def_property_readonly(
            "rest_offsets",
            [](SkelPtr s) {
                alive(*s);
                return view(s->offsets_data(), {py::ssize_t(s->n_joints()), 3}, watched_owner(s, "rest_offsets", s->offsets_storage()));
            },
            "Writable (n_joints, 3) float64 view of the rest offsets from each parent (no copy; writes are recorded); announce "
            "writes with "
            "update(Update.GEOMETRY).")
        .def_property_readonly(
            "end_sites",
            [](Skel& s) {
                py::array_t<double> a({py::ssize_t(alive(s).n_joints()), py::ssize_t(3)});
                std::copy_n(s.end_sites_data(), 3 * s.n_joints(), a.mutable_data());
                return a;
            },
            "(n_joints, 3) end-site offsets (a copy), NaN rows for joints without one.")
        .def_property_readonly(
            "joint_channels",
            [](Skel& s) {
                py::list out;
                for (size_t j = 0; j < alive(s).n_joints(); ++j) {
                    py::list names;
                    for (size_t c = s.channel_offsets()[j]; c < s.channel_offsets()[j + 1]; ++c) names.append(channel_name(s.channels()[c]));
                    out.append(py::tuple(names));
                }
                return out;
            },
            "Per joint, the names of its channels in motion-row order.")
        .def_property_readonly(
            "channel_offsets",
            [](Skel& s) {
                py::array_t<int64_t> a(py::ssize_t(alive(s).n_joints() + 1));
                std::copy(s.channel_offsets().begin(), s.channel_offsets().end(), a.mutable_data());
                return a;
            },
            "(n_joints + 1,) int64: joint j's channels are columns [channel_offsets[j], channel_offsets[j + 1]).")
        .def_property_readonly(
            "rotation_orders",
            [](Skel& s) {
                std::vector<std::string> out;
                for (size_t j = 0; j < alive(s).n_joints(); ++j) out.push_back(s.rotation_order(j));
                return out;
            },
            "Per joint, its rotation channels' axes in order ('ZXY': R = Rz Rx Ry), '' for none.")
        .def_property_readonly("n_bones", [](Skel& s) { return alive(s).n_bones(); }, "Number of bones (joints with a parent).")
        .def_property_readonly(
            "bones",
            [](Skel& s) {
                py::array_t<int32_t> a({py::ssize_t(alive(s).n_bones()), py::ssize_t(2)});
                for (size_t b = 0; b < s.n_bones(); ++b) {
                    a.mutable_at(b, 0) = s.parent(size_t(s.bone_joints()[b]));
                    a.mutable_at(b, 1) = s.bone_joints()[b];
                }
                return a;
            },
            "(n_bones, 2) int32 (a copy): bone b joins joint bones[b, 0] (the parent) to joint bones[b, 1].")
        .def_property_readonly("selection", [](SkelPtr s) { alive(*s); return SkeletonSelection{s}; },
                               "The joint and bone selection masks: skel.selection.joints, skel.selection.bones.")
        .def_property_readonly("animations", [](SkelPtr s) { alive(*s); return Animations{s}; },
                               "The animations by name: skel.animations['take'].frames, .frame_time, .transforms.")
        .def_property_readonly(
            "animation", [](Skel& s) -> py::object {
                if (alive(s).pose().animation.empty()) return py::none();
                return py::str(s.pose().animation);
            },
            "Name of the animation shown, or None at the rest pose.")
        .def_property_readonly("frame", [](Skel& s) { return alive(s).pose().frame; }, "Frame shown (may be fractional).")
        .def(
            "pose",
            [](Skel& s, py::object frame, py::object time, py::object animation) {
                const SkeletonPose p = requested_pose(alive(s), frame, time, animation);
                return transforms_array(pose_of(s, p), s.n_joints());
            },
            py::arg("frame") = py::none(), py::arg("time") = py::none(), py::arg("animation") = py::none(),
            "(n_joints, 4, 4) world transforms (row-major) at a frame (fractional: interpolated, translations "
            "linearly, rotations by slerp) or a time in seconds of an animation (default: the one shown, else the "
            "first); without frame and time, the pose shown. A new array.")
        .def("rest_pose", [](Skel& s) { return transforms_array(pose_of(alive(s), {}), s.n_joints()); },
             "(n_joints, 4, 4) world transforms of the rest pose.")
        .def_property_readonly(
            "points",
            [](Skel& s) {
                const std::vector<double> t = current_transforms(alive(s));
                py::array_t<double> a({py::ssize_t(s.n_joints()), py::ssize_t(3)});
                for (size_t j = 0; j < s.n_joints(); ++j)
                    for (int k = 0; k < 3; ++k) a.mutable_at(py::ssize_t(j), k) = t[16 * j + 4 * size_t(k) + 3];
                return a;
            },
            "(n_joints, 3) joint positions in the pose shown (a copy).")
        .def_property_readonly(
            "bound_meshes",
            [](Skel& s) {
                std::vector<ObjectId> ids;
                for (auto& b : alive(s).bindings()) ids.push_back(b.mesh);
                return ids;
            },
            "Ids of the meshes skinned to the skeleton (scene.plugins.skeleton.attach).")
        .def(
            "skin_weights",
            [](Skel& s, const DataObject& mesh) {
                const SkinBinding* b = alive(s).binding_of(mesh.id());
                if (!b) throw py::value_error("mesh '" + mesh.name() + "' is not bound to skeleton '" + s.name() + "'");
                const py::ssize_t n = py::ssize_t(b->n_vertices()), k = py::ssize_t(b->influences);
                py::array_t<int32_t> j({n, k});
                py::array_t<double> w({n, k});
                std::copy(b->joints->begin(), b->joints->end(), j.mutable_data());
                std::copy(b->weights->begin(), b->weights->end(), w.mutable_data());
                return py::make_tuple(j, w);
            },
            py::arg("mesh"), "(joints (n, k) int32, weights (n, k) float64) of a bound mesh, heaviest first (copies).")
        .def(
            "skin",
            [](Skel& s, DoubleArray points, IntArray joints, DoubleArray weights, py::object frame, py::object time,
               py::object animation, const std::string& method, py::object bind) {
                alive(s);
                if (points.ndim() != 2 || points.shape(1) != 3) throw py::value_error("points must have shape (n, 3)");
                const size_t n = size_t(points.shape(0));
                if (joints.ndim() != 2 || size_t(joints.shape(0)) != n || weights.ndim() != 2 || weights.shape(0) != joints.shape(0) ||
                    weights.shape(1) != joints.shape(1))
                    throw py::value_error("joints and weights must both have shape (" + std::to_string(n) + ", k)");
                if (method != "linear" && method != "dual_quaternion")
                    throw py::value_error("method must be 'linear' or 'dual_quaternion', got '" + method + "'");
                const size_t k = size_t(joints.shape(1)), J = s.n_joints();
                std::vector<int32_t> j32(n * k);
                for (size_t i = 0; i < n * k; ++i) {
                    const int64_t x = joints.data()[i];
                    if (x < 0 || uint64_t(x) >= J) throw py::index_error("joint index " + std::to_string(x) + " out of range [0, " + std::to_string(J) + ")");
                    j32[i] = int32_t(x);
                }
                std::vector<double> bind_t = pose_of(s, {});
                if (!bind.is_none()) {
                    DoubleArray b = bind;
                    if (b.ndim() != 3 || size_t(b.shape(0)) != J || b.shape(1) != 4 || b.shape(2) != 4)
                        throw py::value_error("bind must have shape (" + std::to_string(J) + ", 4, 4)");
                    bind_t.assign(b.data(), b.data() + b.size());
                }
                const std::vector<double> pose = pose_of(s, requested_pose(s, frame, time, animation));
                py::array_t<double> out({py::ssize_t(n), py::ssize_t(3)});
                {
                    py::gil_scoped_release nogil;
                    const std::vector<double> S = skinning_matrices(pose.data(), bind_t.data(), J);
                    if (method == "linear") linear_blend_skinning(points.data(), n, j32.data(), weights.data(), k, S.data(), out.mutable_data());
                    else dual_quaternion_skinning(points.data(), n, j32.data(), weights.data(), k, S.data(), J, out.mutable_data());
                }
                return out;
            },
            py::arg("points"), py::arg("joints"), py::arg("weights"), py::arg("frame") = py::none(), py::arg("time") = py::none(),
            py::arg("animation") = py::none(), py::arg("method") = "linear", py::arg("bind") = py::none(),
            "Skins points (n, 3) given in the bind pose (default: the rest pose; or (n_joints, 4, 4) transforms) to a "
            "pose (as in pose()) with (n, k) joints and weights (used as given, not normalized), by 'linear' blend or "
            "'dual_quaternion' skinning. A new (n, 3) array; nothing in the scene changes.")
        .def("info", [](Skel& s) { return from_value(Value(skeleton_info(alive(s))), nullptr); },
             "Joints, channels, animations, frames, frame time, rotation orders, bound meshes, the pose shown.")
        .def(
            "_show_pose",
            [](Skel& s, const std::string& animation, double frame) {
                alive(s);
                Scene* scene = s.scene();
                // A scope never asked to record: the pose and the bound meshes' points it moves are not
                // recorded, now or as view writes by the next command (Recorder: unrecorded changes).
                std::optional<Recorder::Scope> unrecorded;
                if (scene) unrecorded.emplace(scene->recorder());
                {
                    std::unique_lock<std::recursive_mutex> one_change;
                    if (scene) one_change = scene->backups().lock_changes(s.id());
                    SkeletonPose p{animation, frame};
                    if (scene) check_bindings(*scene, s);
                    s.set_pose(p);
                }
                if (scene) {
                    if (!s.bindings().empty()) follow_pose(*scene, s);
                    py::gil_scoped_release nogil;
                    scene->updated(s.id(), UpdateType::Geometry);
                } else {
                    s.bump_versions(UpdateType::Geometry);
                }
            },
            py::arg("animation"), py::arg("frame"),
            "Playback: shows a pose without recording it (nor the bound meshes' points it moves) and without an undo step "
            "(scene.animation records where playback stops).");
}

}  // namespace of::py_bind

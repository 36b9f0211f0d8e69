#pragma once
// Skeleton: a joint hierarchy (names, parents, rest offsets, the channels
// each joint reads from a motion row) and any number of named animations
// (frames x channels, a frame time), as BVH describes them; the current
// pose (an animation and a frame, or the rest pose); and the meshes skinned
// to it (skeleton_binding.h). Poses are computed on demand
// (skeleton_pose.h); transforms of all frames are cached per animation.
//
// Conventions (BVH's): a joint's local transform is T(offset + position
// channels) * R(rotation channels, composed in the order listed), so
// "Zrotation Xrotation Yrotation" is Rz * Rx * Ry acting on column vectors;
// angles are in degrees; world = world(parent) * local. Joints are stored
// parents first (parents[j] < j, -1 for a root).
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/memory/uninitialized_allocator.h"

namespace of {

enum class Channel : uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

const char* channel_name(Channel c);  // "Xposition", ...
// The channel named s (BVH's names, any letter case); nullopt for others.
std::optional<Channel> parse_channel(const std::string& s);
inline bool is_rotation(Channel c) { return c >= Channel::Xrotation; }
inline int channel_axis(Channel c) { return int(c) % 3; }  // 0 = X, 1 = Y, 2 = Z

struct Joint {
    std::string name;
    int parent = -1;                                // index of the parent, -1 for a root
    std::array<double, 3> offset{0, 0, 0};          // rest offset from the parent
    std::vector<Channel> channels;                  // in the order motion rows give them
    std::optional<std::array<double, 3>> end_site;  // BVH "End Site" offset
};

// Motion: n_frames rows of the skeleton's channels, row-major. A value
// type (copies copy the rows) whose rows live in a shared buffer, so a
// numpy view of them keeps them alive after the animation is replaced.
class Animation {
public:
    Animation() = default;
    Animation(double seconds_per_frame, std::vector<double> values)
        : frame_time(seconds_per_frame), values_(std::make_shared<std::vector<double>>(std::move(values))) {}
    Animation(const Animation& o) : frame_time(o.frame_time), values_(std::make_shared<std::vector<double>>(*o.values_)) {}
    Animation& operator=(const Animation& o) {
        if (this != &o) *this = Animation(o);
        return *this;
    }
    Animation(Animation&&) noexcept = default;
    Animation& operator=(Animation&&) noexcept = default;

    double frame_time = 1.0 / 30.0;  // seconds per frame (> 0)
    std::vector<double>& values() { return *values_; }  // n_frames * n_channels
    const std::vector<double>& values() const { return *values_; }
    // The buffer, for a view that must outlive the animation.
    std::shared_ptr<std::vector<double>> storage() const { return values_; }
    size_t n_frames(size_t n_channels) const { return n_channels ? values_->size() / n_channels : 0; }

private:
    std::shared_ptr<std::vector<double>> values_ = std::make_shared<std::vector<double>>();
};

// The pose a skeleton shows: `frame` of `animation` (fractional frames
// interpolate), or the rest pose when animation is empty.
struct SkeletonPose {
    std::string animation;
    double frame = 0.0;
    bool operator==(const SkeletonPose&) const = default;
};

// A mesh skinned to the skeleton: its points in the bind pose, up to
// `influences` joints per vertex with weights summing to 1, and the joints'
// world transforms (row-major 4x4) at binding. The arrays are immutable and
// shared between clones (undo keeps no copy of them).
enum class SkinningMethod : uint8_t { Linear, DualQuaternion };
struct SkinBinding {
    ObjectId mesh = kNoObject;
    SkinningMethod method = SkinningMethod::Linear;
    size_t influences = 0;                             // per vertex
    std::shared_ptr<const std::vector<double>> rest_points;  // n * 3
    std::shared_ptr<const std::vector<int32_t>> joints;     // n * influences
    std::shared_ptr<const std::vector<double>> weights;     // n * influences
    std::shared_ptr<const std::vector<double>> bind;        // n_joints * 16
    size_t n_vertices() const { return rest_points ? rest_points->size() / 3 : 0; }
};

// World transforms of many poses, filled by the kernels (no zero fill first).
using TransformBuffer = memory::UninitializedVector<double>;

class SkeletonObject : public DataObject {
public:
    static constexpr const char* kTypeName = "Skeleton";
    SkeletonObject() : DataObject(kTypeName) {}

    // Replaces the hierarchy and drops the animations, the pose and the
    // bindings. Throws InvalidInput when a parent does not precede its
    // joint or an offset is not finite.
    void set_joints(const std::vector<Joint>& joints);
    std::vector<Joint> joints() const;  // a copy, as set_joints takes it

    size_t n_joints() const { return names_.size(); }
    size_t n_channels() const { return channel_offsets_.back(); }
    const std::string& joint_name(size_t j) const { return names_[j]; }
    const std::vector<std::string>& joint_names() const { return names_; }
    int parent(size_t j) const { return parents_[j]; }
    const int32_t* parents_data() const { return parents_.data(); }
    // Rest offsets, (n_joints, 3): writable (announce Geometry after writing).
    double* offsets_data() { return offsets_->data(); }
    const double* offsets_data() const { return offsets_->data(); }
    // Their buffer, for a view that must outlive a change of the hierarchy.
    std::shared_ptr<std::vector<double>> offsets_storage() const { return offsets_; }
    // End-site offsets, (n_joints, 3), NaN for joints without one.
    const double* end_sites_data() const { return end_sites_.data(); }
    bool has_end_site(size_t j) const;
    // Every joint's channels one after the other; joint j's are
    // [channel_offsets()[j], channel_offsets()[j + 1]).
    const std::vector<Channel>& channels() const { return channels_; }
    const std::vector<size_t>& channel_offsets() const { return channel_offsets_; }
    // Bones: one per joint with a parent, in joint order; bone b joins
    // parent(bone_joints()[b]) to bone_joints()[b].
    size_t n_bones() const { return bone_joints_.size(); }
    const std::vector<int32_t>& bone_joints() const { return bone_joints_; }
    // Selection masks, one byte (0/1) per joint and per bone: data like the
    // rest (cloned, swapped, encoded); set_joints clears them.
    std::vector<uint8_t> joint_selection, bone_selection;

    // Index of the first joint with this name, or -1.
    int joint_index(const std::string& name) const;
    // "ZXY" for Zrotation Xrotation Yrotation; "" for a joint without rotations.
    std::string rotation_order(size_t joint) const;

    // Animations in the order they were added.
    const std::vector<std::pair<std::string, Animation>>& animations() const { return animations_; }
    Animation* animation(const std::string& name);
    const Animation* animation(const std::string& name) const;
    // The named one; throws InvalidInput listing the animations when there is none.
    const Animation& require_animation(const std::string& name) const;
    // Adds or replaces one (keeping its place); throws InvalidInput when
    // values is not a whole number of rows of n_channels(), a value is not
    // finite, or frame_time is not positive.
    void set_animation(const std::string& name, Animation a);
    // Removes one; the pose falls back to the rest pose if it showed it.
    bool remove_animation(const std::string& name);
    size_t n_frames(const std::string& name) const { return require_animation(name).n_frames(n_channels()); }

    const SkeletonPose& pose() const { return pose_; }
    // Throws InvalidInput for an unknown animation or a frame outside [0, n_frames - 1].
    void set_pose(SkeletonPose p);

    std::vector<SkinBinding>& bindings() { return bindings_; }
    const std::vector<SkinBinding>& bindings() const { return bindings_; }
    const SkinBinding* binding_of(ObjectId mesh) const;

    // World transforms of every frame of an animation, (frames, joints, 4, 4)
    // row-major, computed on first use and kept until the data changes
    // (a setter here, or an announced Geometry update after a view write).
    std::shared_ptr<const TransformBuffer> frame_transforms(const std::string& animation) const;
    // Call after writing through offsets_data() or an animation's values
    // without announcing Geometry (Scene::updated, DataObject::bump_versions).
    void data_changed() { clear_cache(); }

    BoundingBox bounding_box() const override;  // joints and end sites in the current pose
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
    void swap_data(DataObject& other) override;
    size_t data_bytes() const override;

    // Set by follow_pose (skeleton_binding.h): the scene whose events
    // re-pose the bound meshes, and a token that expires with that
    // subscription (when the scene goes). Not part of the data.
    struct Follow {
        const Scene* scene = nullptr;
        std::weak_ptr<const void> token;
    } follow;

private:
    void copy_data_from(const SkeletonObject& src);

    std::vector<std::string> names_;
    std::vector<int32_t> parents_;
    std::vector<int32_t> bone_joints_;  // the joints with a parent
    std::shared_ptr<std::vector<double>> offsets_ = std::make_shared<std::vector<double>>();  // n_joints * 3
    std::vector<double> end_sites_;  // n_joints * 3, NaN where none
    std::vector<Channel> channels_;
    std::vector<size_t> channel_offsets_{0};
    std::vector<std::pair<std::string, Animation>> animations_;
    SkeletonPose pose_;
    std::vector<SkinBinding> bindings_;

    // frame_transforms per animation, valid while the Geometry version is
    // the one they were computed at; setters and swaps clear it.
    struct CachedTransforms {
        std::string animation;
        uint64_t geometry_version = 0;
        std::shared_ptr<const TransformBuffer> transforms;
    };
    void clear_cache();
    mutable std::mutex cache_mutex_;
    mutable std::vector<CachedTransforms> cache_;
};

SkeletonObject* as_skeleton(DataObject* obj);
const SkeletonObject* as_skeleton(const DataObject* obj);

}  // namespace of

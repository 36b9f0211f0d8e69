#include "openflipper/types/skeleton.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "openflipper/core/errors.h"
#include "openflipper/types/skeleton_pose.h"

namespace of {

namespace {

constexpr const char* kChannelNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string format_frame(double f) {
    std::string s = std::to_string(f);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

}  // namespace

const char* channel_name(Channel c) { return kChannelNames[size_t(c)]; }

std::optional<Channel> parse_channel(const std::string& s) {
    const std::string l = lower(s);
    for (size_t i = 0; i < 6; ++i)
        if (l == lower(kChannelNames[i])) return Channel(i);
    return std::nullopt;
}

void SkeletonObject::set_joints(const std::vector<Joint>& joints) {
    for (size_t j = 0; j < joints.size(); ++j) {
        const Joint& jt = joints[j];
        if (jt.name.empty() || jt.name.find('\n') != std::string::npos)
            throw InvalidInput("skeleton: joint " + std::to_string(j) + " needs a name on one line");
        if (jt.parent < -1 || jt.parent >= int(j))
            throw InvalidInput("skeleton: joint " + std::to_string(j) + " ('" + jt.name + "') has parent " +
                               std::to_string(jt.parent) + "; a parent must come before its joint (or be -1)");
        for (double v : jt.offset)
            if (!std::isfinite(v)) throw InvalidInput("skeleton: joint '" + jt.name + "' has a non-finite offset");
        if (jt.end_site)
            for (double v : *jt.end_site)
                if (!std::isfinite(v)) throw InvalidInput("skeleton: joint '" + jt.name + "' has a non-finite end site");
    }
    names_.clear();
    parents_.clear();
    bone_joints_.clear();
    offsets_ = std::make_shared<std::vector<double>>();
    end_sites_.clear();
    channels_.clear();
    channel_offsets_.assign(1, 0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const Joint& jt : joints) {
        names_.push_back(jt.name);
        if (jt.parent >= 0) bone_joints_.push_back(int32_t(parents_.size()));
        parents_.push_back(jt.parent);
        offsets_->insert(offsets_->end(), jt.offset.begin(), jt.offset.end());
        if (jt.end_site) end_sites_.insert(end_sites_.end(), jt.end_site->begin(), jt.end_site->end());
        else end_sites_.insert(end_sites_.end(), {nan, nan, nan});
        channels_.insert(channels_.end(), jt.channels.begin(), jt.channels.end());
        channel_offsets_.push_back(channels_.size());
    }
    joint_selection.assign(names_.size(), 0);
    bone_selection.assign(bone_joints_.size(), 0);
    animations_.clear();
    pose_ = {};
    bindings_.clear();
    clear_cache();
}

std::vector<Joint> SkeletonObject::joints() const {
    std::vector<Joint> out(n_joints());
    for (size_t j = 0; j < n_joints(); ++j) {
        out[j].name = names_[j];
        out[j].parent = parents_[j];
        std::copy_n(offsets_->data() + 3 * j, 3, out[j].offset.begin());
        if (has_end_site(j)) out[j].end_site = std::array<double, 3>{end_sites_[3 * j], end_sites_[3 * j + 1], end_sites_[3 * j + 2]};
        out[j].channels.assign(channels_.begin() + std::ptrdiff_t(channel_offsets_[j]),
                               channels_.begin() + std::ptrdiff_t(channel_offsets_[j + 1]));
    }
    return out;
}

bool SkeletonObject::has_end_site(size_t j) const { return !std::isnan(end_sites_[3 * j]); }

int SkeletonObject::joint_index(const std::string& name) const {
    auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end() ? -1 : int(it - names_.begin());
}

std::string SkeletonObject::rotation_order(size_t joint) const {
    std::string order;
    for (size_t c = channel_offsets_[joint]; c < channel_offsets_[joint + 1]; ++c)
        if (is_rotation(channels_[c])) order += char('X' + channel_axis(channels_[c]));
    return order;
}

Animation* SkeletonObject::animation(const std::string& name) {
    for (auto& [n, a] : animations_)
        if (n == name) return &a;
    return nullptr;
}

const Animation* SkeletonObject::animation(const std::string& name) const {
    return const_cast<SkeletonObject*>(this)->animation(name);
}

const Animation& SkeletonObject::require_animation(const std::string& name) const {
    if (const Animation* a = animation(name)) return *a;
    std::string known;
    for (auto& [n, a] : animations_) known += (known.empty() ? "'" : ", '") + n + "'";
    throw InvalidInput("skeleton '" + this->name() + "' has no animation '" + name + "' (has: " +
                       (known.empty() ? "none" : known) + ")");
}

void SkeletonObject::set_animation(const std::string& name, Animation a) {
    if (name.empty() || name.find('\n') != std::string::npos) throw InvalidInput("skeleton: an animation needs a name on one line");
    if (!(a.frame_time > 0.0) || !std::isfinite(a.frame_time))
        throw InvalidInput("skeleton: animation '" + name + "' needs a positive frame time, got " + std::to_string(a.frame_time));
    const size_t c = n_channels();
    const std::vector<double>& v = a.values();
    if ((c == 0 && !v.empty()) || (c && v.size() % c))
        throw InvalidInput("skeleton: animation '" + name + "' has " + std::to_string(v.size()) +
                           " values, not a whole number of rows of the skeleton's " + std::to_string(c) + " channels");
    for (size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            throw InvalidInput("skeleton: animation '" + name + "' has a non-finite value in frame " +
                               std::to_string(i / c) + ", channel " + std::to_string(i % c));
    if (Animation* old = animation(name)) *old = std::move(a);
    else animations_.emplace_back(name, std::move(a));
    if (pose_.animation == name) pose_.frame = std::clamp(pose_.frame, 0.0, std::max(0.0, double(n_frames(name)) - 1));
    clear_cache();
}

bool SkeletonObject::remove_animation(const std::string& name) {
    auto it = std::find_if(animations_.begin(), animations_.end(), [&](auto& p) { return p.first == name; });
    if (it == animations_.end()) return false;
    animations_.erase(it);
    if (pose_.animation == name) pose_ = {};
    clear_cache();
    return true;
}

void SkeletonObject::set_pose(SkeletonPose p) {
    if (!p.animation.empty()) {
        const size_t n = n_frames(p.animation);
        if (!(p.frame >= 0.0 && p.frame <= std::max(0.0, double(n) - 1)))
            throw InvalidInput("skeleton '" + name() + "': frame " + format_frame(p.frame) + " is outside animation '" +
                               p.animation + "' (frames 0 to " + std::to_string(n ? n - 1 : 0) + ")");
    } else {
        p.frame = 0.0;
    }
    pose_ = std::move(p);
}

const SkinBinding* SkeletonObject::binding_of(ObjectId mesh) const {
    for (auto& b : bindings_)
        if (b.mesh == mesh) return &b;
    return nullptr;
}

std::shared_ptr<const TransformBuffer> SkeletonObject::frame_transforms(const std::string& name) const {
    const Animation& a = require_animation(name);
    const uint64_t version = this->version(UpdateType::Geometry);
    std::lock_guard lock(cache_mutex_);
    for (auto& c : cache_)
        if (c.animation == name && c.geometry_version == version) return c.transforms;
    auto t = std::make_shared<TransformBuffer>();
    t->resize(a.n_frames(n_channels()) * n_joints() * 16);
    pose_all_frames(*this, a, t->data());
    std::erase_if(cache_, [&](auto& c) { return c.animation == name; });
    cache_.push_back({name, version, t});
    return t;
}

void SkeletonObject::clear_cache() {
    std::lock_guard lock(cache_mutex_);
    cache_.clear();
}

BoundingBox SkeletonObject::bounding_box() const {
    BoundingBox b;
    const std::vector<double> world = current_transforms(*this);
    for (size_t j = 0; j < n_joints(); ++j) {
        const double* m = &world[16 * j];
        const double p[3] = {m[3], m[7], m[11]};
        b.extend(p);
        if (has_end_site(j)) {
            const double* e = &end_sites_[3 * j];
            double q[3];
            for (int k = 0; k < 3; ++k) q[k] = m[4 * k] * e[0] + m[4 * k + 1] * e[1] + m[4 * k + 2] * e[2] + m[4 * k + 3];
            b.extend(q);
        }
    }
    return b;
}

void SkeletonObject::copy_data_from(const SkeletonObject& src) {
    names_ = src.names_;
    parents_ = src.parents_;
    bone_joints_ = src.bone_joints_;
    joint_selection = src.joint_selection;
    bone_selection = src.bone_selection;
    offsets_ = std::make_shared<std::vector<double>>(*src.offsets_);
    end_sites_ = src.end_sites_;
    channels_ = src.channels_;
    channel_offsets_ = src.channel_offsets_;
    animations_ = src.animations_;
    pose_ = src.pose_;
    bindings_ = src.bindings_;
    clear_cache();
}

std::unique_ptr<DataObject> SkeletonObject::clone() const {
    auto copy = std::make_unique<SkeletonObject>();
    copy_base_into(*copy);
    copy->copy_data_from(*this);
    return copy;
}

void SkeletonObject::assign_data(const DataObject& src) {
    const auto* s = as_skeleton(&src);
    if (!s) throw InvalidInput("Skeleton::assign_data: source is a " + src.type_name());
    copy_data_from(*s);
}

void SkeletonObject::swap_data(DataObject& other) {
    auto* o = as_skeleton(&other);
    if (!o) throw InvalidInput("Skeleton::swap_data: other is a " + other.type_name());
    names_.swap(o->names_);
    parents_.swap(o->parents_);
    bone_joints_.swap(o->bone_joints_);
    joint_selection.swap(o->joint_selection);
    bone_selection.swap(o->bone_selection);
    offsets_.swap(o->offsets_);
    end_sites_.swap(o->end_sites_);
    channels_.swap(o->channels_);
    channel_offsets_.swap(o->channel_offsets_);
    animations_.swap(o->animations_);
    std::swap(pose_, o->pose_);
    bindings_.swap(o->bindings_);
    clear_cache();
    o->clear_cache();
}

size_t SkeletonObject::data_bytes() const {
    size_t n = sizeof(*this) + n_joints() * (sizeof(std::string) + 4 + 48 + 1) + n_bones() * 5 + channels_.size();
    for (auto& [name, a] : animations_) n += name.size() + a.values().size() * sizeof(double);
    for (auto& b : bindings_) n += sizeof(b);  // the arrays are shared, not copied
    return n;
}

SkeletonObject* as_skeleton(DataObject* obj) { return dynamic_cast<SkeletonObject*>(obj); }
const SkeletonObject* as_skeleton(const DataObject* obj) { return dynamic_cast<const SkeletonObject*>(obj); }

}  // namespace of

#include "openflipper/types/skeleton_codec.h"

#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include "openflipper/core/errors.h"

namespace of {

std::string animation_slot(const std::string& animation) { return "animations/" + animation; }

namespace {

const std::string kFrameTimePrefix = "frame_time/";

std::string join_lines(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? "\n" : "") + items[i];
    return out;
}

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> out;
    if (s.empty()) return out;
    std::istringstream in(s);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

const NdArray& array_of(const EncodedObject& e, const std::string& name, DType dtype, std::vector<int64_t> shape) {
    auto it = e.arrays.find(name);
    if (it == e.arrays.end()) throw InvalidInput("Skeleton: the encoded data has no array '" + name + "'");
    NdArray want{dtype, std::move(shape), nullptr};
    if (it->second.dtype != dtype || it->second.shape != want.shape)
        throw InvalidInput("Skeleton: array '" + name + "' is " + it->second.describe() + ", expected " + want.describe());
    return it->second;
}

template <class T>
const T& attribute(const EncodedObject& e, const std::string& name) {
    auto it = e.attributes.find(name);
    if (it == e.attributes.end() || !std::holds_alternative<T>(it->second))
        throw InvalidInput("Skeleton: the encoded data has no attribute '" + name + "' of the right type");
    return std::get<T>(it->second);
}

// A selection mask (one 0/1 byte per element) as a bool array of n elements.
NdArray bool_array(const std::vector<uint8_t>& mask, size_t n) {
    std::vector<std::byte> b(n, std::byte{0});
    for (size_t i = 0; i < n && i < mask.size(); ++i) b[i] = std::byte(mask[i] != 0);
    return NdArray::from_bytes(DType::Bool, {int64_t(n)}, std::move(b));
}

void read_mask(const NdArray& a, std::vector<uint8_t>& mask) {
    mask.assign(a.size(), 0);
    for (size_t i = 0; i < a.size(); ++i) mask[i] = a.data()[i] != std::byte{0};
}

}  // namespace

ValueDict skeleton_info(const SkeletonObject& s) {
    ValueDict d;
    d["joints"] = int64_t(s.n_joints());
    d["channels"] = int64_t(s.n_channels());
    d["animations"] = int64_t(s.animations().size());
    const std::string& shown = s.pose().animation;
    const std::string main = !shown.empty() ? shown : s.animations().empty() ? std::string() : s.animations().front().first;
    if (!main.empty()) {
        const Animation& a = s.require_animation(main);
        d["frames"] = int64_t(a.n_frames(s.n_channels()));
        d["frame_time"] = a.frame_time;
    }
    int64_t roots = 0, end_sites = 0;
    std::set<std::string> orders;
    for (size_t j = 0; j < s.n_joints(); ++j) {
        roots += s.parent(j) < 0;
        end_sites += s.has_end_site(j);
        if (auto o = s.rotation_order(j); !o.empty()) orders.insert(o);
    }
    d["roots"] = roots;
    d["end_sites"] = end_sites;
    std::vector<std::string> order_list(orders.begin(), orders.end());
    std::string joined;
    for (auto& o : order_list) joined += (joined.empty() ? "" : ", ") + o;
    d["rotation_orders"] = joined;
    d["bound_meshes"] = int64_t(s.bindings().size());
    d["animation"] = shown;
    d["frame"] = s.pose().frame;
    return d;
}

EncodedObject encode_skeleton(const SkeletonObject& s) {
    EncodedObject e;
    e.type = SkeletonObject::kTypeName;
    const int64_t J = int64_t(s.n_joints()), C = int64_t(s.n_channels());
    e.arrays["parents"] = NdArray::copy_of(s.parents_data(), {J});
    e.arrays["offsets"] = NdArray::copy_of(s.offsets_data(), {J, 3});
    e.arrays["end_sites"] = NdArray::copy_of(s.end_sites_data(), {J, 3});
    std::vector<int32_t> counts(static_cast<size_t>(J));
    for (size_t j = 0; j < size_t(J); ++j) counts[j] = int32_t(s.channel_offsets()[j + 1] - s.channel_offsets()[j]);
    e.arrays["channel_counts"] = NdArray::copy_of(counts.data(), {J});
    std::vector<uint8_t> kinds(s.channels().size());
    for (size_t c = 0; c < kinds.size(); ++c) kinds[c] = uint8_t(s.channels()[c]);
    e.arrays["channels"] = NdArray::copy_of(kinds.data(), {C});
    std::vector<std::string> names;
    for (auto& [name, a] : s.animations()) {
        names.push_back(name);
        e.arrays[animation_slot(name)] = NdArray::copy_of(a.values().data(), {int64_t(a.n_frames(size_t(C))), C});
        e.attributes[kFrameTimePrefix + name] = a.frame_time;
    }
    e.arrays["selection.joints"] = bool_array(s.joint_selection, s.n_joints());
    e.arrays["selection.bones"] = bool_array(s.bone_selection, s.n_bones());
    e.attributes["joint_names"] = join_lines(s.joint_names());
    e.attributes["animation_names"] = join_lines(names);
    e.attributes["pose_animation"] = s.pose().animation;
    e.attributes["pose_frame"] = s.pose().frame;
    return e;
}

std::unique_ptr<SkeletonObject> decode_skeleton(const EncodedObject& e) {
    const std::vector<std::string> names = split_lines(attribute<std::string>(e, "joint_names"));
    const int64_t J = int64_t(names.size());
    auto parents = array_of(e, "parents", DType::Int32, {J}).values<int32_t>();
    auto offsets = array_of(e, "offsets", DType::Float64, {J, 3}).values<double>();
    auto ends = array_of(e, "end_sites", DType::Float64, {J, 3}).values<double>();
    auto counts = array_of(e, "channel_counts", DType::Int32, {J}).values<int32_t>();
    int64_t C = 0;
    for (int32_t c : counts) {
        if (c < 0) throw InvalidInput("Skeleton: array 'channel_counts' has a negative count");
        C += c;
    }
    auto kinds = array_of(e, "channels", DType::UInt8, {C}).values<uint8_t>();
    std::vector<Joint> joints(static_cast<size_t>(J));
    size_t next = 0;
    for (size_t j = 0; j < size_t(J); ++j) {
        joints[j].name = names[j];
        joints[j].parent = parents[j];
        std::memcpy(joints[j].offset.data(), &offsets[3 * j], 3 * sizeof(double));
        if (!std::isnan(ends[3 * j])) joints[j].end_site = std::array<double, 3>{ends[3 * j], ends[3 * j + 1], ends[3 * j + 2]};
        for (int32_t c = 0; c < counts[j]; ++c, ++next) {
            if (kinds[next] > uint8_t(Channel::Zrotation)) throw InvalidInput("Skeleton: array 'channels' has an unknown channel code");
            joints[j].channels.push_back(Channel(kinds[next]));
        }
    }
    auto s = std::make_unique<SkeletonObject>();
    s->set_joints(joints);
    for (const std::string& name : split_lines(attribute<std::string>(e, "animation_names"))) {
        auto it = e.arrays.find(animation_slot(name));
        if (it == e.arrays.end() || it->second.dtype != DType::Float64 || it->second.shape.size() != 2 || it->second.shape[1] != C)
            throw InvalidInput("Skeleton: array '" + animation_slot(name) + "' is missing or not float64 (frames, " +
                               std::to_string(C) + ")");
        auto v = it->second.values<double>();
        s->set_animation(name, Animation(attribute<double>(e, kFrameTimePrefix + name), {v.begin(), v.end()}));
    }
    s->set_pose({attribute<std::string>(e, "pose_animation"), attribute<double>(e, "pose_frame")});
    // Selections (absent from encodings made before skeletons had them: nothing selected).
    if (e.arrays.count("selection.joints"))
        read_mask(array_of(e, "selection.joints", DType::Bool, {J}), s->joint_selection);
    if (e.arrays.count("selection.bones"))
        read_mask(array_of(e, "selection.bones", DType::Bool, {int64_t(s->n_bones())}), s->bone_selection);
    return s;
}

std::vector<ArraySlot> skeleton_arrays(SkeletonObject& s) {
    std::vector<ArraySlot> out;
    out.push_back({"rest_offsets", s.offsets_data(), DType::Float64, {int64_t(s.n_joints()), 3}, UpdateType::Geometry});
    for (auto& [name, a] : s.animations()) {
        Animation* anim = s.animation(name);
        out.push_back({animation_slot(name), anim->values().data(), DType::Float64,
                       {int64_t(a.n_frames(s.n_channels())), int64_t(s.n_channels())}, UpdateType::Geometry});
    }
    s.joint_selection.resize(s.n_joints(), 0);
    s.bone_selection.resize(s.n_bones(), 0);
    out.push_back({"selection.joints", s.joint_selection.data(), DType::Bool, {int64_t(s.n_joints())}, UpdateType::Selection});
    out.push_back({"selection.bones", s.bone_selection.data(), DType::Bool, {int64_t(s.n_bones())}, UpdateType::Selection});
    return out;
}

void assign_skeleton_array(SkeletonObject& s, const std::string& name, const NdArray& a) {
    for (const ArraySlot& slot : skeleton_arrays(s)) {
        if (slot.name != name) continue;
        if (a.dtype != slot.dtype || a.shape != slot.shape)
            throw InvalidInput("Skeleton: array '" + name + "' is " + NdArray{slot.dtype, slot.shape, nullptr}.describe() +
                               ", got " + a.describe());
        if (slot.dtype == DType::Bool) {  // a selection mask: bytes 0 or 1
            auto* mask = static_cast<uint8_t*>(slot.data);
            for (size_t i = 0; i < a.size(); ++i) mask[i] = a.data()[i] != std::byte{0};
            return;
        }
        for (double v : a.values<double>())
            if (!std::isfinite(v)) throw InvalidInput("Skeleton: array '" + name + "' must hold finite values");
        std::memcpy(slot.data, a.data(), a.nbytes());
        s.data_changed();
        return;
    }
    std::string known;
    for (const ArraySlot& slot : skeleton_arrays(s)) known += (known.empty() ? "" : ", ") + slot.name;
    throw InvalidInput("Skeleton: no array '" + name + "' (has: " + known + ")");
}

}  // namespace of

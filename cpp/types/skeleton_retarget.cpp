#include "openflipper/types/skeleton_retarget.h"

#include <cmath>
#include <set>

#include "openflipper/core/errors.h"
#include "openflipper/types/parallel_chunks.h"
#include "openflipper/types/skeleton_pose.h"

namespace of {

namespace {

// A joint's rotation and position channels: kinds and motion-row columns.
struct JointChannels {
    std::vector<Channel> rotations, positions;
    std::vector<size_t> rotation_columns, position_columns;
};

JointChannels channels_of(const SkeletonObject& s, size_t j) {
    JointChannels out;
    for (size_t c = s.channel_offsets()[j]; c < s.channel_offsets()[j + 1]; ++c) {
        const Channel ch = s.channels()[c];
        (is_rotation(ch) ? out.rotations : out.positions).push_back(ch);
        (is_rotation(ch) ? out.rotation_columns : out.position_columns).push_back(c);
    }
    return out;
}

bool three_axes(const std::vector<Channel>& r) {
    return r.size() == 3 && std::set<int>{channel_axis(r[0]), channel_axis(r[1]), channel_axis(r[2])}.size() == 3;
}

double bone_length_sum(const SkeletonObject& s) {
    double sum = 0;
    for (size_t j = 0; j < s.n_joints(); ++j)
        if (s.parent(j) >= 0) sum += std::hypot(s.offsets_data()[3 * j], s.offsets_data()[3 * j + 1], s.offsets_data()[3 * j + 2]);
    return sum;
}

// source joint of each target joint.
std::vector<size_t> correspondence(const SkeletonObject& src, const SkeletonObject& tgt, const RetargetOptions& o) {
    if (src.n_joints() != tgt.n_joints())
        throw InvalidInput("retarget: source '" + src.name() + "' has " + std::to_string(src.n_joints()) + " joints, target '" +
                           tgt.name() + "' has " + std::to_string(tgt.n_joints()) + "; the skeletons need the same topology");
    for (auto& [from, to] : o.joint_map)
        if (src.joint_index(from) < 0) throw InvalidInput("retarget: joint_map names '" + from + "', which the source has not");
    std::vector<int> of_target(tgt.n_joints(), -1);
    std::vector<size_t> target_of(src.n_joints());
    for (size_t j = 0; j < src.n_joints(); ++j) {
        auto it = o.joint_map.find(src.joint_name(j));
        const std::string& name = it == o.joint_map.end() ? src.joint_name(j) : it->second;
        const int t = tgt.joint_index(name);
        if (t < 0)
            throw InvalidInput("retarget: source joint '" + src.joint_name(j) + "' maps to '" + name +
                               "', which the target has not (give it in joint_map)");
        if (of_target[size_t(t)] >= 0)
            throw InvalidInput("retarget: source joints '" + src.joint_name(size_t(of_target[size_t(t)])) + "' and '" +
                               src.joint_name(j) + "' both map to target joint '" + name + "'");
        of_target[size_t(t)] = int(j);
        target_of[j] = size_t(t);
    }
    for (size_t j = 0; j < src.n_joints(); ++j) {
        const int p = src.parent(j), tp = tgt.parent(target_of[j]);
        if ((p < 0) != (tp < 0) || (p >= 0 && target_of[size_t(p)] != size_t(tp)))
            throw InvalidInput("retarget: source joint '" + src.joint_name(j) + "' has parent '" +
                               (p < 0 ? std::string("(none)") : src.joint_name(size_t(p))) + "', its target '" +
                               tgt.joint_name(target_of[j]) + "' has parent '" +
                               (tp < 0 ? std::string("(none)") : tgt.joint_name(size_t(tp))) + "'; the topologies differ");
    }
    std::vector<size_t> out(tgt.n_joints());
    for (size_t t = 0; t < tgt.n_joints(); ++t) out[t] = size_t(of_target[t]);
    return out;
}

}  // namespace

Animation retarget(const SkeletonObject& source, const std::string& animation, const SkeletonObject& target,
                   const RetargetOptions& options) {
    const Animation& a = source.require_animation(animation);
    const std::vector<size_t> from = correspondence(source, target, options);
    double scale = 1.0;
    if (options.scale) scale = *options.scale;
    else if (const double s = bone_length_sum(source); s > 0) scale = bone_length_sum(target) / s;
    if (!std::isfinite(scale)) throw InvalidInput("retarget: scale must be finite");

    std::vector<JointChannels> sc(target.n_joints()), tc(target.n_joints());
    std::vector<bool> copy_rotations(target.n_joints());
    for (size_t t = 0; t < target.n_joints(); ++t) {
        sc[t] = channels_of(source, from[t]);
        tc[t] = channels_of(target, t);
        copy_rotations[t] = sc[t].rotations == tc[t].rotations;
        if (!copy_rotations[t] && !three_axes(tc[t].rotations))
            throw InvalidInput("retarget: target joint '" + target.joint_name(t) + "' has rotation channels '" +
                               target.rotation_order(t) + "', which cannot hold the rotations '" +
                               source.rotation_order(from[t]) + "' of source joint '" + source.joint_name(from[t]) + "'");
    }
    const size_t frames = a.n_frames(source.n_channels()), in_width = source.n_channels(), out_width = target.n_channels();
    Animation out(a.frame_time, std::vector<double>(frames * out_width, 0.0));
    detail::parallel_chunks(frames, 64, 4, [&](size_t, size_t b, size_t e) {
        for (size_t f = b; f < e; ++f) {
            const double* in = a.values().data() + f * in_width;
            double* row = out.values().data() + f * out_width;
            for (size_t t = 0; t < target.n_joints(); ++t) {
                const JointChannels &s = sc[t], &d = tc[t];
                if (copy_rotations[t]) {
                    for (size_t i = 0; i < s.rotations.size(); ++i) row[d.rotation_columns[i]] = in[s.rotation_columns[i]];
                } else {
                    double angles[3];
                    for (size_t i = 0; i < s.rotations.size(); ++i) angles[i] = in[s.rotation_columns[i]];
                    const glm::dquat q = euler_to_quat(s.rotations.data(), angles, s.rotations.size());
                    quat_to_euler(q, d.rotations.data(), angles);
                    for (size_t i = 0; i < 3; ++i) row[d.rotation_columns[i]] = angles[i];
                }
                double shift[3] = {0, 0, 0};
                for (size_t i = 0; i < s.positions.size(); ++i) shift[channel_axis(s.positions[i])] += in[s.position_columns[i]];
                for (size_t i = 0; i < d.positions.size(); ++i) row[d.position_columns[i]] = scale * shift[channel_axis(d.positions[i])];
            }
        }
    });
    return out;
}

}  // namespace of

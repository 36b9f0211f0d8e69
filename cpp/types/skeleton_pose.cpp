#include "openflipper/types/skeleton_pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "openflipper/types/batch_trig.h"
#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

constexpr double kRadians = std::numbers::pi / 180.0;

// A rotation as 3 columns and a translation: what the all-frames kernel
// composes (cheaper than quaternions for the one product per channel).
struct Rigid {
    double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // r[column][row]
    double t[3] = {0, 0, 0};
};

// Columns (u, v) become (c u + s v, -s u + c v): r * R_x mixes columns
// (1, 2), r * R_y (2, 0), r * R_z (0, 1). Fixed indices keep the columns
// in registers.
template <int U, int V>
inline void mix_columns(Rigid& m, double c, double s) {
    for (int k = 0; k < 3; ++k) {
        const double cu = m.r[U][k], cv = m.r[V][k];
        m.r[U][k] = c * cu + s * cv;
        m.r[V][k] = -s * cu + c * cv;
    }
}

// r = r * R_axis(angle), given the angle's cosine and sine.
inline void rotate_columns(Rigid& m, int axis, double c, double s) {
    switch (axis) {
        case 0: return mix_columns<1, 2>(m, c, s);
        case 1: return mix_columns<2, 0>(m, c, s);
        default: return mix_columns<0, 1>(m, c, s);
    }
}

// A motion row with the sines and cosines of its values (all of them: the
// few position channels cost less than picking the rotations out).
struct Row {
    const double* values = nullptr;  // nullptr: the rest pose
    const double* sines = nullptr;
    const double* cosines = nullptr;
};

// Row for values, its trigonometry computed into scratch (2 * n_channels).
Row trig_row(const SkeletonObject& s, const double* values, double* scratch) {
    if (!values) return {};
    const size_t n = s.n_channels();
    sincos_degrees(values, n, scratch, scratch + n);
    return {values, scratch, scratch + n};
}

// Joint j's translation from its parent: offset + position channels.
inline void local_translation(const SkeletonObject& s, size_t j, const Row& row, double* t) {
    const double* off = s.offsets_data() + 3 * j;
    t[0] = off[0], t[1] = off[1], t[2] = off[2];
    if (!row.values) return;
    const auto& ch = s.channels();
    for (size_t c = s.channel_offsets()[j]; c < s.channel_offsets()[j + 1]; ++c)
        if (!is_rotation(ch[c])) t[channel_axis(ch[c])] += row.values[c];
}

// m.r = m.r * (joint j's rotation channels, in order).
inline void apply_rotations(const SkeletonObject& s, size_t j, const Row& row, Rigid& m) {
    if (!row.values) return;
    const auto& ch = s.channels();
    for (size_t c = s.channel_offsets()[j]; c < s.channel_offsets()[j + 1]; ++c)
        if (is_rotation(ch[c])) rotate_columns(m, channel_axis(ch[c]), row.cosines[c], row.sines[c]);
}

// The local transform of joint j.
inline Rigid local_rigid(const SkeletonObject& s, size_t j, const Row& row) {
    Rigid m;
    local_translation(s, j, row, m.t);
    apply_rotations(s, j, row, m);
    return m;
}

// world = parent * local, written row-major into out (16 doubles).
inline Rigid compose(const Rigid& p, const Rigid& l) {
    Rigid w;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) w.r[c][k] = p.r[0][k] * l.r[c][0] + p.r[1][k] * l.r[c][1] + p.r[2][k] * l.r[c][2];
    for (int k = 0; k < 3; ++k) w.t[k] = p.r[0][k] * l.t[0] + p.r[1][k] * l.t[1] + p.r[2][k] * l.t[2] + p.t[k];
    return w;
}

inline void store(const Rigid& m, double* out) {
    for (int k = 0; k < 3; ++k) {
        out[4 * k + 0] = m.r[0][k];
        out[4 * k + 1] = m.r[1][k];
        out[4 * k + 2] = m.r[2][k];
        out[4 * k + 3] = m.t[k];
    }
    out[12] = out[13] = out[14] = 0.0;
    out[15] = 1.0;
}

// One pose into out, with `world` as scratch (n_joints entries).
// world = parent * T(t) * R: the parent's rotation takes the translation,
// then the joint's rotations act on the parent's columns directly (no
// separate local matrix to multiply).
void pose_into(const SkeletonObject& s, const Row& row, Rigid* world, double* out) {
    for (size_t j = 0; j < s.n_joints(); ++j) {
        Rigid& w = world[j];
        const int p = s.parent(j);
        if (p < 0) {
            w = Rigid{};
            local_translation(s, j, row, w.t);
        } else {
            const Rigid& pw = world[p];
            double t[3];
            local_translation(s, j, row, t);
            for (int c = 0; c < 3; ++c)
                for (int k = 0; k < 3; ++k) w.r[c][k] = pw.r[c][k];
            for (int k = 0; k < 3; ++k) w.t[k] = pw.r[0][k] * t[0] + pw.r[1][k] * t[1] + pw.r[2][k] * t[2] + pw.t[k];
        }
        apply_rotations(s, j, row, w);
        store(w, out + 16 * j);
    }
}

glm::dquat axis_quat(int axis, double degrees) {
    glm::dvec3 a(0.0);
    a[axis] = 1.0;
    return glm::angleAxis(degrees * kRadians, a);
}

}  // namespace

void pose_row(const SkeletonObject& s, const double* row, double* out) {
    std::vector<Rigid> world(s.n_joints());
    std::vector<double> trig(2 * s.n_channels());
    pose_into(s, trig_row(s, row, trig.data()), world.data(), out);
}

void pose_all_frames(const SkeletonObject& s, const Animation& a, double* out) {
    const size_t n = a.n_frames(s.n_channels()), stride = 16 * s.n_joints(), channels = s.n_channels();
    detail::parallel_chunks(n, 32, 4, [&](size_t, size_t b, size_t e) {
        std::vector<Rigid> world(s.n_joints());
        std::vector<double> trig(2 * channels);
        for (size_t f = b; f < e; ++f)
            pose_into(s, trig_row(s, a.values().data() + f * channels, trig.data()), world.data(), out + f * stride);
    });
}

void local_transforms(const SkeletonObject& s, const double* row, LocalTransform* out) {
    std::vector<double> trig(2 * s.n_channels());
    const Row motion = trig_row(s, row, trig.data());
    for (size_t j = 0; j < s.n_joints(); ++j) {
        const Rigid m = local_rigid(s, j, motion);
        glm::dmat3 r;
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) r[c][k] = m.r[c][k];
        out[j].rotation = glm::quat_cast(r);
        out[j].translation = {m.t[0], m.t[1], m.t[2]};
    }
}

void world_transforms(const SkeletonObject& s, const LocalTransform* locals, double* out) {
    std::vector<Rigid> world(s.n_joints());
    for (size_t j = 0; j < s.n_joints(); ++j) {
        Rigid local;
        const glm::dmat3 r = glm::mat3_cast(locals[j].rotation);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) local.r[c][k] = r[c][k];
        for (int k = 0; k < 3; ++k) local.t[k] = locals[j].translation[k];
        const int p = s.parent(j);
        world[j] = p < 0 ? local : compose(world[p], local);
        store(world[j], out + 16 * j);
    }
}

void pose_at_frame(const SkeletonObject& s, const Animation& a, double frame, double* out) {
    const size_t n = a.n_frames(s.n_channels()), channels = s.n_channels();
    if (n == 0) return pose_row(s, nullptr, out);
    frame = std::clamp(frame, 0.0, double(n - 1));
    const double f0 = std::floor(frame), t = frame - f0;
    const size_t i0 = size_t(f0);
    if (t == 0.0) return pose_row(s, a.values().data() + i0 * channels, out);
    std::vector<LocalTransform> l0(s.n_joints()), l1(s.n_joints());
    local_transforms(s, a.values().data() + i0 * channels, l0.data());
    local_transforms(s, a.values().data() + (i0 + 1) * channels, l1.data());
    for (size_t j = 0; j < s.n_joints(); ++j) {
        l0[j].rotation = glm::slerp(l0[j].rotation, l1[j].rotation, t);  // takes the shorter arc
        l0[j].translation = glm::mix(l0[j].translation, l1[j].translation, t);
    }
    world_transforms(s, l0.data(), out);
}

std::vector<double> current_transforms(const SkeletonObject& s) {
    std::vector<double> out(16 * s.n_joints());
    const SkeletonPose& p = s.pose();
    if (p.animation.empty()) pose_row(s, nullptr, out.data());
    else pose_at_frame(s, s.require_animation(p.animation), p.frame, out.data());
    return out;
}

glm::dquat euler_to_quat(const Channel* order, const double* degrees, size_t n) {
    glm::dquat q(1, 0, 0, 0);
    for (size_t i = 0; i < n; ++i) q = q * axis_quat(channel_axis(order[i]), degrees[i]);
    return q;
}

void quat_to_euler(const glm::dquat& q, const Channel* order, double* degrees) {
    // R = R_i(a) R_j(b) R_k(c) (Tait-Bryan): with e = +1 for a cyclic order
    // (XYZ, YZX, ZXY) and -1 otherwise, R[i][k] = e sin b,
    // a = atan2(-e R[j][k], R[k][k]) and c = atan2(-e R[i][j], R[i][i]).
    const int i = channel_axis(order[0]), j = channel_axis(order[1]), k = channel_axis(order[2]);
    const double e = (j == (i + 1) % 3) ? 1.0 : -1.0;
    const glm::dmat3 m = glm::mat3_cast(q);
    auto R = [&](int row, int col) { return m[col][row]; };  // glm is column-major
    const double cb = std::hypot(R(i, i), R(i, j));
    double a, b = std::atan2(e * R(i, k), cb), c;
    if (cb > 1e-12) {
        a = std::atan2(-e * R(j, k), R(k, k));
        c = std::atan2(-e * R(i, j), R(i, i));
    } else {  // gimbal lock: only a + c (or a - c) is defined; put it all in a
        a = std::atan2(e * R(k, j), R(j, j));
        c = 0.0;
    }
    degrees[0] = a / kRadians;
    degrees[1] = b / kRadians;
    degrees[2] = c / kRadians;
}

}  // namespace of

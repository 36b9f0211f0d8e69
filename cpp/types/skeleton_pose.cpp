#include "openflipper/types/skeleton_pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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

// r = r * R_axis(angle): the two columns the axis does not keep mix.
inline void rotate_columns(Rigid& m, int axis, double degrees) {
    const double a = degrees * kRadians, c = std::cos(a), s = std::sin(a);
    // R_x: columns (1, 2); R_y: (2, 0); R_z: (0, 1); each pair (u, v) becomes
    // (c u + s v, -s u + c v).
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int k = 0; k < 3; ++k) {
        const double cu = m.r[u][k], cv = m.r[v][k];
        m.r[u][k] = c * cu + s * cv;
        m.r[v][k] = -s * cu + c * cv;
    }
}

// The local transform of joint j from its channel values (nullptr: rest).
inline Rigid local_rigid(const SkeletonObject& s, size_t j, const double* row) {
    Rigid m;
    const double* off = s.offsets_data() + 3 * j;
    m.t[0] = off[0], m.t[1] = off[1], m.t[2] = off[2];
    if (!row) return m;
    const auto& ch = s.channels();
    for (size_t c = s.channel_offsets()[j]; c < s.channel_offsets()[j + 1]; ++c) {
        if (is_rotation(ch[c])) rotate_columns(m, channel_axis(ch[c]), row[c]);
        else m.t[channel_axis(ch[c])] += row[c];
    }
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
void pose_into(const SkeletonObject& s, const double* row, Rigid* world, double* out) {
    for (size_t j = 0; j < s.n_joints(); ++j) {
        const Rigid local = local_rigid(s, j, row);
        const int p = s.parent(j);
        world[j] = p < 0 ? local : compose(world[p], local);
        store(world[j], out + 16 * j);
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
    pose_into(s, row, world.data(), out);
}

void pose_all_frames(const SkeletonObject& s, const Animation& a, double* out) {
    const size_t n = a.n_frames(s.n_channels()), stride = 16 * s.n_joints(), channels = s.n_channels();
    detail::parallel_chunks(n, 32, 4, [&](size_t, size_t b, size_t e) {
        std::vector<Rigid> world(s.n_joints());
        for (size_t f = b; f < e; ++f) pose_into(s, a.values().data() + f * channels, world.data(), out + f * stride);
    });
}

void local_transforms(const SkeletonObject& s, const double* row, LocalTransform* out) {
    for (size_t j = 0; j < s.n_joints(); ++j) {
        const Rigid m = local_rigid(s, j, row);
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

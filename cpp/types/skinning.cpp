#include "openflipper/types/skinning.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

constexpr size_t kMinChunk = 1 << 14;

// A joint's skinning transform as a unit dual quaternion: real part r (the
// rotation), dual part d = t r / 2 (the translation t), each (x, y, z, w).
struct DualQuat {
    double r[4], d[4];
};

// m: a rigid 3x4 row-major matrix.
DualQuat to_dual_quat(const double* m) {
    glm::dmat3 rot;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) rot[c][k] = m[4 * k + c];
    const glm::dquat r = glm::normalize(glm::quat_cast(rot));
    const glm::dquat d = glm::dquat(0.0, m[3], m[7], m[11]) * r * 0.5;
    return {{r.x, r.y, r.z, r.w}, {d.x, d.y, d.z, d.w}};
}

inline void cross(const double* a, const double* b, double* out) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

std::vector<double> skinning_matrices(const double* pose, const double* bind, size_t n_joints) {
    std::vector<double> out(12 * n_joints);
    for (size_t j = 0; j < n_joints; ++j) {
        const double* P = pose + 16 * j;
        const double* B = bind + 16 * j;
        // inverse(B) = (R^T, -R^T t) for a rigid B.
        double inv[12];
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) inv[4 * r + c] = B[4 * c + r];
            inv[4 * r + 3] = -(B[r] * B[3] + B[4 + r] * B[7] + B[8 + r] * B[11]);
        }
        double* S = &out[12 * j];
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 4; ++c) {
                double v = P[4 * r + 0] * inv[c] + P[4 * r + 1] * inv[4 + c] + P[4 * r + 2] * inv[8 + c];
                S[4 * r + c] = c == 3 ? v + P[4 * r + 3] : v;
            }
        }
    }
    return out;
}

void linear_blend_skinning(const double* points, size_t n, const int32_t* joints, const double* weights, size_t k,
                           const double* skin, double* out) {
    detail::parallel_chunks(n, kMinChunk, 4, [&](size_t, size_t b, size_t e) {
        for (size_t v = b; v < e; ++v) {
            double m[12] = {};
            for (size_t i = 0; i < k; ++i) {
                const double w = weights[v * k + i];
                const double* S = skin + 12 * size_t(joints[v * k + i]);
                for (int c = 0; c < 12; ++c) m[c] += w * S[c];
            }
            const double* p = points + 3 * v;
            for (int r = 0; r < 3; ++r) out[3 * v + r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
        }
    });
}

void dual_quaternion_skinning(const double* points, size_t n, const int32_t* joints, const double* weights, size_t k,
                              const double* skin, size_t n_joints, double* out) {
    std::vector<DualQuat> dq(n_joints);
    for (size_t j = 0; j < n_joints; ++j) dq[j] = to_dual_quat(skin + 12 * j);
    detail::parallel_chunks(n, kMinChunk, 4, [&](size_t, size_t b, size_t e) {
        for (size_t v = b; v < e; ++v) {
            double r[4] = {}, d[4] = {};
            const DualQuat& first = dq[size_t(joints[v * k])];
            for (size_t i = 0; i < k; ++i) {
                const DualQuat& q = dq[size_t(joints[v * k + i])];
                const double dot = q.r[0] * first.r[0] + q.r[1] * first.r[1] + q.r[2] * first.r[2] + q.r[3] * first.r[3];
                const double w = dot < 0 ? -weights[v * k + i] : weights[v * k + i];
                for (int c = 0; c < 4; ++c) r[c] += w * q.r[c], d[c] += w * q.d[c];
            }
            const double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
            for (int c = 0; c < 4; ++c) r[c] /= len, d[c] /= len;
            // p' = p + 2 v x (v x p + w p) + t, t = 2 (w v_d - w_d v + v x v_d), (v, w) = r, (v_d, w_d) = d.
            const double* p = points + 3 * v;
            double a[3], t[3], u[3];
            cross(r, p, a);
            for (int c = 0; c < 3; ++c) a[c] += r[3] * p[c];
            cross(r, a, u);
            cross(r, d, t);
            for (int c = 0; c < 3; ++c)
                out[3 * v + c] = p[c] + 2.0 * u[c] + 2.0 * (r[3] * d[c] - d[3] * r[c] + t[c]);
        }
    });
}

}  // namespace of

#include "skeleton_shape.h"

#include <cmath>
#include <numbers>

#include "openflipper/types/skeleton_pose.h"

namespace of::skeleton_shape {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Joint positions and end-site points of world transforms t (n * 16, row-major).
void positions(const SkeletonObject& s, const std::vector<double>& t, std::vector<Vec3>& joints, std::vector<Vec3>& tips) {
    const double* e = s.end_sites_data();
    for (size_t j = 0; j < s.n_joints(); ++j) {
        const double* m = &t[16 * j];
        joints.push_back({m[3], m[7], m[11]});
        if (!s.has_end_site(j)) continue;
        const double* o = e + 3 * j;
        Vec3 q;
        for (size_t k = 0; k < 3; ++k) q[k] = m[4 * k] * o[0] + m[4 * k + 1] * o[1] + m[4 * k + 2] * o[2] + m[4 * k + 3];
        tips.push_back(q);
    }
}

double rest_diagonal(const SkeletonObject& s) {
    std::vector<double> t(16 * s.n_joints());
    pose_row(s, nullptr, t.data());
    std::vector<Vec3> joints, tips;
    positions(s, t, joints, tips);
    joints.insert(joints.end(), tips.begin(), tips.end());
    if (joints.empty()) return 0;
    Vec3 lo = joints[0], hi = joints[0];
    for (const Vec3& p : joints)
        for (size_t k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    return norm(sub(hi, lo));
}

}  // namespace

Shape shape_of(const SkeletonObject& s) {
    Shape out;
    std::vector<Vec3> tips;
    positions(s, current_transforms(s), out.joints, tips);
    for (size_t b = 0; b < s.n_bones(); ++b) {
        const auto j = size_t(s.bone_joints()[b]);
        out.segments.push_back({out.joints[size_t(s.parent(j))], out.joints[j], int64_t(b)});
    }
    size_t tip = 0;
    for (size_t j = 0; j < s.n_joints(); ++j)
        if (s.has_end_site(j)) out.segments.push_back({out.joints[j], tips[tip++], -1});
    const double diag = rest_diagonal(s);
    out.joint_radius = kJointRadius * (diag > 0 ? diag : 1.0);
    return out;
}

size_t n_segments(const SkeletonObject& s) {
    size_t n = s.n_bones();
    for (size_t j = 0; j < s.n_joints(); ++j) n += s.has_end_site(j);
    return n;
}

std::array<Vec3, 6> octahedron(const Vec3& a, const Vec3& b) {
    const Vec3 d = sub(b, a);
    const double len = norm(d);
    std::array<Vec3, 6> c;
    c.fill(a);
    if (!(len > 0)) return c;
    // A direction off the axis: the coordinate axis least aligned with it.
    size_t k = 0;
    for (size_t i = 1; i < 3; ++i)
        if (std::abs(d[i]) < std::abs(d[k])) k = i;
    Vec3 off{0, 0, 0};
    off[k] = 1;
    Vec3 e1 = cross(d, off);
    const double l1 = norm(e1);
    for (double& v : e1) v *= kRingWidth * len / l1;
    Vec3 e2 = cross(d, e1);  // |d| |e1| = len * kRingWidth * len
    for (double& v : e2) v /= len;
    const double sign[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (size_t r = 0; r < 4; ++r)
        for (size_t i = 0; i < 3; ++i) c[r + 1][i] = a[i] + kRingAt * d[i] + sign[r][0] * e1[i] + sign[r][1] * e2[i];
    c[5] = b;
    return c;
}

const std::array<std::array<int, 3>, 8>& octahedron_faces() {
    // e1, e2, d form a right-handed frame (e2 = d x e1), so the ring runs counter-clockwise seen from b.
    static const std::array<std::array<int, 3>, 8> f = {{{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4},
                                                         {5, 1, 2}, {5, 2, 3}, {5, 3, 4}, {5, 4, 1}}};
    return f;
}

const std::vector<Vec3>& unit_sphere_points() {
    static const std::vector<Vec3> p = [] {
        std::vector<Vec3> out;
        for (int i = 0; i <= kSphereStacks; ++i) {
            const double theta = std::numbers::pi * i / kSphereStacks;
            for (int j = 0; j <= kSphereSlices; ++j) {
                const double phi = 2 * std::numbers::pi * j / kSphereSlices;
                out.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
            }
        }
        return out;
    }();
    return p;
}

const std::vector<std::array<uint32_t, 3>>& unit_sphere_triangles() {
    static const std::vector<std::array<uint32_t, 3>> t = [] {
        std::vector<std::array<uint32_t, 3>> out;
        const auto at = [](int i, int j) { return uint32_t(i * (kSphereSlices + 1) + j); };
        for (int i = 0; i < kSphereStacks; ++i)
            for (int j = 0; j < kSphereSlices; ++j) {
                out.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                out.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
            }
        return out;
    }();
    return t;
}

}  // namespace of::skeleton_shape

#include "skeleton_gpu.h"

#include <cmath>
#include <numeric>

#include "openflipper/core/errors.h"
#include "skeleton_shape.h"

namespace of {

namespace {

using namespace skeleton_shape;
using Color = std::array<float, 3>;

// The vertex arrays the builder uploads.
struct Buffers {
    std::vector<float> positions, normals;
    std::vector<uint32_t> colors, edges, triangles;

    uint32_t add(const Vec3& p, const Vec3& n, const Color& c) {
        for (size_t k = 0; k < 3; ++k) positions.push_back(float(p[k])), normals.push_back(float(n[k]));
        colors.push_back(pack_rgba8(c[0], c[1], c[2], 1.0f));
        return uint32_t(colors.size() - 1);
    }
};

Vec3 face_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0)
        for (double& x : n) x /= l;
    return n;
}

Buffers build(const SkeletonObject& s) {
    using namespace skeleton_colors;
    const Shape shape = shape_of(s);
    auto color_of = [&](const Segment& seg) {
        const bool selected = seg.bone >= 0 && size_t(seg.bone) < s.bone_selection.size() && s.bone_selection[size_t(seg.bone)];
        return selected ? kSelectedColor : kBoneColor;
    };
    Buffers b;
    for (const Segment& seg : shape.segments) {
        const Color c = color_of(seg);
        b.edges.push_back(b.add(seg.a, {0, 0, 0}, c));
        b.edges.push_back(b.add(seg.b, {0, 0, 0}, c));
    }
    for (const Segment& seg : shape.segments) {
        const Color c = color_of(seg);
        const auto corners = octahedron(seg.a, seg.b);
        for (const auto& f : octahedron_faces()) {
            const Vec3 n = face_normal(corners[size_t(f[0])], corners[size_t(f[1])], corners[size_t(f[2])]);
            for (int k : f) b.triangles.push_back(b.add(corners[size_t(k)], n, c));
        }
    }
    const auto& unit = unit_sphere_points();
    for (size_t j = 0; j < shape.joints.size(); ++j) {
        const bool selected = j < s.joint_selection.size() && s.joint_selection[j];
        const Color c = selected ? kSelectedColor : kJointColor;
        const uint32_t first = uint32_t(b.colors.size());
        const Vec3& p = shape.joints[j];
        for (const Vec3& u : unit) {
            const double r = shape.joint_radius;
            b.add({p[0] + r * u[0], p[1] + r * u[1], p[2] + r * u[2]}, u, c);
        }
        for (const auto& t : unit_sphere_triangles())
            for (uint32_t k : t) b.triangles.push_back(first + k);
    }
    return b;
}

class SkeletonGpu final : public GpuGeometryBuilder {
public:
    void update(const DataObject& obj, GpuBuild& b) const override {
        const SkeletonObject* s = as_skeleton(&obj);
        if (!s) throw InvalidInput("skeleton GPU geometry cannot draw a " + obj.type_name());
        // Skeletons are small: any change rebuilds the whole geometry.
        Buffers d = build(*s);
        GpuGeometry& g = b.geometry;
        b.upload(g.positions, d.positions);
        b.upload(g.normals, d.normals);
        b.upload(g.colors, d.colors);
        b.upload(g.edges, d.edges);
        b.upload(g.triangles, d.triangles);
        g.n_vertices = uint32_t(d.colors.size());
        g.n_edge_indices = uint32_t(d.edges.size());
        g.n_triangle_indices = uint32_t(d.triangles.size());
        g.has_vertex_colors = true;
        b.triangle_primitive.resize(d.triangles.size() / 3);
        std::iota(b.triangle_primitive.begin(), b.triangle_primitive.end(), 0u);
    }
};

}  // namespace

SkeletonGpuLayout SkeletonGpuLayout::of(const SkeletonObject& s) {
    SkeletonGpuLayout l;
    l.octahedra_count = uint32_t(3 * octahedron_faces().size() * n_segments(s));
    l.spheres_first = l.octahedra_count;
    l.spheres_count = uint32_t(3 * unit_sphere_triangles().size() * s.n_joints());
    return l;
}

std::shared_ptr<const GpuGeometryBuilder> skeleton_gpu() { return std::make_shared<SkeletonGpu>(); }

}  // namespace of

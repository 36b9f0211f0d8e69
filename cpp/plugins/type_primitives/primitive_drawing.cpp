#include "primitive_drawing.h"

#include <cmath>
#include <numbers>

#include "openflipper/core/errors.h"
#include "openflipper/types/primitive_objects.h"

namespace of {

namespace {

struct Arrays {
    std::vector<double> points, normals, colors;  // colors: RGB per point, or empty
    std::vector<int64_t> lines, triangles;

    int64_t add(const Vec3& p, const Vec3& n = {0, 0, 0}) {
        points.insert(points.end(), p.begin(), p.end());
        normals.insert(normals.end(), n.begin(), n.end());
        return int64_t(points.size() / 3 - 1);
    }
    void line(int64_t a, int64_t b) { lines.push_back(a), lines.push_back(b); }
    void segment(const Vec3& a, const Vec3& b) { line(add(a), add(b)); }

    DrawArrays finish() const {
        DrawArrays d;
        const int64_t n = int64_t(points.size() / 3);
        d.points = NdArray::copy_of(points.data(), {n, 3});
        if (!lines.empty()) d.lines = NdArray::copy_of(lines.data(), {int64_t(lines.size() / 2), 2});
        if (!triangles.empty()) {
            d.triangles = NdArray::copy_of(triangles.data(), {int64_t(triangles.size() / 3), 3});
            d.normals = NdArray::copy_of(normals.data(), {n, 3});
        }
        if (!colors.empty()) d.colors = NdArray::copy_of(colors.data(), {n, 3});
        return d;
    }
};

Vec3 add(const Vec3& a, const Vec3& b, double s = 1) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
Vec3 unit(const Vec3& a) {
    double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return l > 0 ? Vec3{a[0] / l, a[1] / l, a[2] / l} : Vec3{0, 0, 1};
}
// A unit vector perpendicular to unit n: x for n = z (a plane's width runs along it).
Vec3 perpendicular(const Vec3& n) { return unit(std::abs(n[1]) < 0.9 ? cross({0, 1, 0}, n) : cross({0, 0, 1}, n)); }

Arrays plane(const PlaneObject& p) {
    Arrays a;
    const Vec3 n = unit(p.normal), e1 = perpendicular(n), e2 = cross(n, e1);
    const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k) a.add(add(add(p.point, e1, su[k] * p.width / 2), e2, sv[k] * p.height / 2), n);
    a.triangles = {0, 1, 2, 0, 2, 3};
    for (int64_t k = 0; k < 4; ++k) a.line(k, (k + 1) % 4);
    return a;
}

Arrays sphere(const SphereObject& s) {
    Arrays a;
    for (int i = 0; i <= kSphereStacks; ++i) {
        const double theta = std::numbers::pi * i / kSphereStacks;
        for (int j = 0; j <= kSphereSlices; ++j) {
            const double phi = 2 * std::numbers::pi * j / kSphereSlices;
            const Vec3 n{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
            a.add(add(s.center, n, s.radius), n);
        }
    }
    auto at = [](int i, int j) { return int64_t(i) * (kSphereSlices + 1) + j; };
    for (int i = 0; i < kSphereStacks; ++i)
        for (int j = 0; j < kSphereSlices; ++j) {
            // Counter-clockwise seen from outside; the poles' degenerate halves left out.
            if (i != 0) a.triangles.insert(a.triangles.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
            if (i + 1 != kSphereStacks) a.triangles.insert(a.triangles.end(), {at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
            a.line(at(i, j), at(i + 1, j));
            if (i != 0) a.line(at(i, j), at(i, j + 1));
        }
    return a;
}

Arrays camera(const CameraObject& c) {
    Arrays a;
    for (const Vec3& p : c.frustum_corners()) a.add(p);
    for (int64_t k = 0; k < 4; ++k) a.line(k, (k + 1) % 4), a.line(4 + k, 4 + (k + 1) % 4), a.line(k, 4 + k);
    return a;
}

Arrays light(const LightObject& l) {
    Arrays a;
    const double h = kLightGlyphSize / 2;
    const Vec3 d = unit(l.direction);
    if (l.kind != LightKind::Directional)
        for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) a.segment(add(l.position, axis, -h), add(l.position, axis, h));
    if (l.kind == LightKind::Directional) {
        const Vec3 e1 = perpendicular(d), e2 = cross(d, e1);
        for (const Vec3& off : {Vec3{0, 0, 0}, e1, e2, add({0, 0, 0}, e1, -1), add({0, 0, 0}, e2, -1)}) {
            const Vec3 start = add(l.position, off, h);
            a.segment(start, add(start, d, 2 * kLightGlyphSize));
        }
    }
    if (l.kind == LightKind::Spot) {
        const Vec3 e1 = perpendicular(d), e2 = cross(d, e1);
        const double r = 2 * kLightGlyphSize * std::tan(l.spot_angle * std::numbers::pi / 180);
        const Vec3 centre = add(l.position, d, 2 * kLightGlyphSize);
        for (const Vec3& e : {e1, e2, add({0, 0, 0}, e1, -1), add({0, 0, 0}, e2, -1)}) a.segment(l.position, add(centre, e, r));
    }
    a.colors.clear();
    for (size_t i = 0; i < a.points.size() / 3; ++i) a.colors.insert(a.colors.end(), l.color.begin(), l.color.end());
    return a;
}

Arrays coordsys(const CoordsysObject& c) {
    Arrays a;
    const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const Vec3& axis : axes) {
        a.segment({0, 0, 0}, add({0, 0, 0}, axis, c.size));
        for (int k = 0; k < 2; ++k) a.colors.insert(a.colors.end(), axis.begin(), axis.end());
    }
    return a;
}

}  // namespace

DrawArrays primitive_draw_arrays(const DataObject& obj) {
    if (auto* p = dynamic_cast<const PlaneObject*>(&obj)) return plane(*p).finish();
    if (auto* s = dynamic_cast<const SphereObject*>(&obj)) return sphere(*s).finish();
    if (auto* c = dynamic_cast<const CameraObject*>(&obj)) return camera(*c).finish();
    if (auto* l = dynamic_cast<const LightObject*>(&obj)) return light(*l).finish();
    if (auto* c = dynamic_cast<const CoordsysObject*>(&obj)) return coordsys(*c).finish();
    throw InvalidInput(obj.type_name() + " is not a primitive object");
}

}  // namespace of

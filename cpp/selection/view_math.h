#pragma once
// Camera math shared by picking and lasso kernels: a view is a view matrix,
// a projection matrix (both 4x4, column-major, OpenGL conventions) and a
// viewport size. Window coordinates: (0,0) is the top-left corner of the
// top-left pixel, y points down, pixel (i, j) has its center at (i+0.5, j+0.5).
#include <array>

namespace of::sel {

using Mat4 = std::array<double, 16>;  // column-major: m[col*4 + row]
using Vec3 = std::array<double, 3>;

struct ViewParams {
    Mat4 view{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    Mat4 projection{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    int width = 0;
    int height = 0;
};

// A ray o + t d; t is shared by all objects of one pick (object-space rays
// keep the world-space parameter).
struct Ray {
    Vec3 origin{0, 0, 0};
    Vec3 direction{0, 0, 1};
};

Mat4 mul(const Mat4& a, const Mat4& b);
// Inverse of a general 4x4 matrix; returns false (and leaves out unchanged) if singular.
bool invert(const Mat4& m, Mat4& out);

// Clip coordinates of point p (3 doubles) under m.
struct Clip {
    double x, y, z, w;
};
inline Clip clip_of(const Mat4& m, const double* p) {
    return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
            m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14], m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15]};
}

// p' = M p (w = 1, divided) and d' = M d (w = 0).
Vec3 transform_point(const Mat4& m, const Vec3& p);
Vec3 transform_vector(const Mat4& m, const Vec3& d);

// Throws InvalidInput if the viewport is empty or the matrices are singular / not finite.
void check_view(const ViewParams& v);

// Window coordinates farther than this from the origin are refused: no
// window is that large, and float rays (Embree's) overflow beyond.
constexpr double kMaxWindowCoordinate = double(1 << 24);

// Throws InvalidInput naming (x, y) unless both are finite and within
// +-kMaxWindowCoordinate.
void check_window_point(double x, double y);

// The world-space ray through window point (x, y), from the near plane
// towards the far plane (t = 0 at near, t = 1 at far). Precondition: check_view.
// Throws InvalidInput for a point check_window_point refuses, or when the
// ray is not finite.
Ray window_ray(const ViewParams& v, double x, double y);
// The same ray in the space of an object whose model matrix is `model`
// (InvalidInput when the transform is singular or the ray becomes non-finite).
Ray to_object(const Ray& world, const Mat4& model);

}  // namespace of::sel

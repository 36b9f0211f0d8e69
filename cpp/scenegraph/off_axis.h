#pragma once
// Off-axis (head-tracked) projection after Kooima, "Generalized Perspective
// Projection" (2008): an eye at any position in front of a planar screen
// rectangle sees the image that is correct for it when the view looks along
// the screen's normal from the eye and the frustum passes through the
// screen's corners. Screens and eyes are in one physical frame (the room or
// tracker frame, e.g. meters). Stereo is the same call once per eye.
#include <array>

namespace of {

using Mat4 = std::array<double, 16>;  // column-major
using Vec3 = std::array<double, 3>;

// A screen rectangle by three corners, seen from the front (the side the
// eye is on): lower left, lower right, upper left.
struct Screen {
    Vec3 lower_left{-0.5, -0.5, 0}, lower_right{0.5, -0.5, 0}, upper_left{-0.5, 0.5, 0};
};

// The screen's orthonormal frame: right (lower_left -> lower_right), up, and
// the normal towards the eye; center and size.
struct ScreenFrame {
    Vec3 right, up, normal, center;
    double width = 0, height = 0;
};

// Throws InvalidInput unless the corners span a rectangle of positive size
// (right and up perpendicular within 1e-6).
ScreenFrame screen_frame(const Screen& screen);

// Room -> eye space: rotation into the screen's frame, then the eye to the origin.
Mat4 off_axis_view(const Screen& screen, const Vec3& eye);
// The frustum through the corners at near, OpenGL clip conventions.
// Throws InvalidInput when the eye is not in front of the screen or unless 0 < near < far.
Mat4 off_axis_projection(const Screen& screen, const Vec3& eye, double near_plane, double far_plane);
// Distance of the eye in front of the screen plane (negative behind it).
double eye_distance(const Screen& screen, const Vec3& eye);

}  // namespace of

#include "openflipper/scenegraph/off_axis.h"

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "openflipper/core/errors.h"

namespace of {
namespace {

glm::dvec3 g(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 a(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

ScreenFrame screen_frame(const Screen& s) {
    glm::dvec3 pa = g(s.lower_left), pb = g(s.lower_right), pc = g(s.upper_left);
    glm::dvec3 across = pb - pa, upward = pc - pa;
    double w = glm::length(across), h = glm::length(upward);
    if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h))
        throw InvalidInput("screen: the corners must span a rectangle of positive size (got width " + std::to_string(w) +
                           ", height " + std::to_string(h) + ")");
    glm::dvec3 vr = across / w, vu = upward / h;
    if (std::fabs(glm::dot(vr, vu)) > 1e-6)
        throw InvalidInput("screen: lower_left->lower_right and lower_left->upper_left must be perpendicular");
    ScreenFrame f;
    f.right = a(vr);
    f.up = a(vu);
    f.normal = a(glm::normalize(glm::cross(vr, vu)));
    f.center = a(pa + 0.5 * (across + upward));
    f.width = w;
    f.height = h;
    return f;
}

double eye_distance(const Screen& s, const Vec3& eye) {
    ScreenFrame f = screen_frame(s);
    return glm::dot(g(eye) - g(s.lower_left), g(f.normal));
}

Mat4 off_axis_view(const Screen& s, const Vec3& eye) {
    ScreenFrame f = screen_frame(s);
    glm::dvec3 vr = g(f.right), vu = g(f.up), vn = g(f.normal), pe = g(eye);
    // Rows of the rotation are the screen axes (M^T), then translate the eye to the origin.
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = vr[c];
        m[c][1] = vu[c];
        m[c][2] = vn[c];
    }
    m[3] = glm::dvec4(-glm::dot(vr, pe), -glm::dot(vu, pe), -glm::dot(vn, pe), 1.0);
    Mat4 out;
    const double* p = glm::value_ptr(m);
    std::copy(p, p + 16, out.begin());
    return out;
}

Mat4 off_axis_projection(const Screen& s, const Vec3& eye, double n, double far_plane) {
    if (!(n > 0 && far_plane > n)) throw InvalidInput("off_axis_projection: need 0 < near < far");
    ScreenFrame f = screen_frame(s);
    glm::dvec3 vr = g(f.right), vu = g(f.up), vn = g(f.normal), pe = g(eye);
    glm::dvec3 va = g(s.lower_left) - pe, vb = g(s.lower_right) - pe, vc = g(s.upper_left) - pe;
    double d = -glm::dot(va, vn);
    if (!(d > 1e-9)) throw InvalidInput("off_axis_projection: the eye is not in front of the screen (distance " + std::to_string(d) + ")");
    double l = glm::dot(vr, va) * n / d, r = glm::dot(vr, vb) * n / d;
    double b = glm::dot(vu, va) * n / d, t = glm::dot(vu, vc) * n / d;
    glm::dmat4 p = glm::frustum(l, r, b, t, n, far_plane);
    Mat4 out;
    const double* q = glm::value_ptr(p);
    std::copy(q, q + 16, out.begin());
    return out;
}

}  // namespace of

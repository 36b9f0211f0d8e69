#include "openflipper/scenegraph/camera.h"

#include <algorithm>
#include <cmath>
#define GLM_FORCE_DEPTH_ZERO_TO_ONE_OFF
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "openflipper/core/errors.h"

namespace of {
namespace {

glm::dvec3 g(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 a(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
Mat4 to_array(const glm::dmat4& m) {
    Mat4 r;
    const double* p = glm::value_ptr(m);
    std::copy(p, p + 16, r.begin());
    return r;
}
glm::dmat4 to_glm(const Mat4& m) { return glm::make_mat4(m.data()); }
constexpr double kPi = 3.14159265358979323846;

// Refused at the call: a NaN or an infinity would only surface at the next
// snapshot, as a blank image or a generic error.
void require_finite(const std::string& what, double v) {
    if (!std::isfinite(v)) throw InvalidInput(what + " must be finite, got " + std::to_string(v));
}
void require_finite(const std::string& what, const Vec3& v) {
    for (double x : v)
        if (!std::isfinite(x))
            throw InvalidInput(what + " must be finite, got (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " +
                               std::to_string(v[2]) + ")");
}
// The result of a move must be representable too (zoom(1e-300) sends the eye past the largest double).
void require_finite_result(const std::string& fn, const glm::dvec3& eye, const glm::dvec3& center) {
    const double d = glm::length(center - eye);
    if (!std::isfinite(eye.x + eye.y + eye.z + center.x + center.y + center.z) || !std::isfinite(d))
        throw InvalidInput(fn + ": the camera would leave the range of doubles (eye-center distance " + std::to_string(d) +
                           "); nothing was changed");
}

}  // namespace

void Camera::look_at(const Vec3& eye, const Vec3& center, const Vec3& up) {
    require_finite("look_at: eye", eye);
    require_finite("look_at: center", center);
    require_finite("look_at: up", up);
    glm::dvec3 d = g(center) - g(eye);
    if (!std::isfinite(glm::length(d)))
        throw InvalidInput("look_at: eye and center are too far apart (their distance overflows a double)");
    if (glm::length(d) <= 0) throw InvalidInput("look_at: eye and center coincide");
    if (glm::length(glm::cross(d, g(up))) <= 1e-12 * glm::length(d) * glm::length(g(up)))
        throw InvalidInput("look_at: up is parallel to the view direction (or zero)");
    double old = glm::length(g(center_) - g(eye_));
    eye_ = eye;
    center_ = center;
    up_ = a(glm::normalize(g(up)));
    if (projection_ == Projection::Orthographic && old > 0) ortho_half_height_ *= glm::length(d) / old;
    fit_near_far();
}

void Camera::perspective(double fovy_deg) {
    if (!(fovy_deg > 0 && fovy_deg < 180)) throw InvalidInput("perspective: fovy_deg must lie in (0, 180), got " + std::to_string(fovy_deg));
    fovy_deg_ = fovy_deg;
    projection_ = Projection::Perspective;
}

void Camera::orthographic() {
    if (projection_ != Projection::Orthographic)
        ortho_half_height_ = glm::length(g(center_) - g(eye_)) * std::tan(fovy_deg_ * kPi / 360.0);
    projection_ = Projection::Orthographic;
}

void Camera::view_all(const BoundingBox& bbox) {
    if (!bbox.valid) return;
    bounds_ = bbox;
    glm::dvec3 lo = g(bbox.min), hi = g(bbox.max);
    glm::dvec3 c = 0.5 * (lo + hi);
    double r = std::max(0.5 * glm::length(hi - lo), 1e-9);
    glm::dvec3 dir = glm::normalize(g(center_) - g(eye_));
    double half = fovy_deg_ * kPi / 360.0;
    double ratio = double(width_) / double(height_);
    double half_min = ratio < 1 ? std::atan(std::tan(half) * ratio) : half;
    double dist = r / std::sin(half_min);
    center_ = a(c);
    eye_ = a(c - dir * dist);
    ortho_half_height_ = ratio < 1 ? r / ratio : r;
    fit_near_far();
}

void Camera::view_all_tight(const BoundingBox& bbox, double margin) {
    if (!bbox.valid) return;
    if (projection_ == Projection::OffAxis) return view_all(bbox);
    bounds_ = bbox;
    glm::dvec3 lo = g(bbox.min), hi = g(bbox.max), c = 0.5 * (lo + hi);
    glm::dvec3 f = glm::normalize(g(center_) - g(eye_));
    glm::dvec3 right = glm::normalize(glm::cross(f, g(up_))), upward = glm::cross(right, f);
    double ratio = double(width_) / double(height_), keep = 1.0 - std::clamp(margin, 0.0, 0.5);
    double tan_y = std::tan(fovy_deg_ * kPi / 360.0), tan_x = tan_y * ratio;
    bool ortho = projection_ == Projection::Orthographic;
    double dist = 1e-9, half_h = 1e-12, sx = 0, sy = 0;
    // The distance at which every corner is seen inside the frame, and the NDC middle of their image.
    auto fit = [&] {
        dist = 1e-9, half_h = 1e-12;
        double corner[8][3];
        for (int k = 0; k < 8; ++k) {
            glm::dvec3 o = glm::dvec3((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z) - c;
            double x = glm::dot(o, right), y = glm::dot(o, upward), z = -glm::dot(o, f);  // z: towards the eye
            corner[k][0] = x, corner[k][1] = y, corner[k][2] = z;
            dist = std::max({dist, z + std::abs(x) / (tan_x * keep), z + std::abs(y) / (tan_y * keep)});
            half_h = std::max({half_h, std::abs(y) / keep, std::abs(x) / (ratio * keep)});
        }
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (auto& p : corner) {
            double depth = dist - p[2];
            x0 = std::min(x0, p[0] / (depth * tan_x)), x1 = std::max(x1, p[0] / (depth * tan_x));
            y0 = std::min(y0, p[1] / (depth * tan_y)), y1 = std::max(y1, p[1] / (depth * tan_y));
        }
        sx = 0.5 * (x0 + x1), sy = 0.5 * (y0 + y1);
    };
    fit();
    // A perspective image of the box is lopsided (near corners look larger): the view axis moves
    // towards the image's middle and the distance is fitted again, until it is centered.
    for (int pass = 0; !ortho && pass < 8 && (std::abs(sx) > 1e-4 || std::abs(sy) > 1e-4); ++pass) {
        c += right * (sx * dist * tan_x) + upward * (sy * dist * tan_y);
        fit();
    }
    if (ortho) {
        ortho_half_height_ = half_h;
        dist = std::max(0.5 * glm::length(hi - lo), 1e-9) * 3.0;  // any distance in front of the box
    }
    center_ = a(c);
    eye_ = a(c - f * dist);
    fit_near_far();
}

void Camera::orbit(double yaw_deg, double pitch_deg) {
    require_finite("orbit: yaw_deg", yaw_deg);
    require_finite("orbit: pitch_deg", pitch_deg);
    glm::dvec3 c = g(center_), e = g(eye_), u = g(up_);
    glm::dvec3 off = e - c;
    glm::dmat4 ry = glm::rotate(glm::dmat4(1), -yaw_deg * kPi / 180.0, u);
    off = glm::dvec3(ry * glm::dvec4(off, 0));
    glm::dvec3 right = glm::normalize(glm::cross(-off, u));
    glm::dmat4 rx = glm::rotate(glm::dmat4(1), -pitch_deg * kPi / 180.0, right);
    off = glm::dvec3(rx * glm::dvec4(off, 0));
    u = glm::normalize(glm::dvec3(rx * glm::dvec4(u, 0)));
    require_finite_result("orbit", c + off, c);
    eye_ = a(c + off);
    up_ = a(u);
    fit_near_far();
}

void Camera::pan(double dx_px, double dy_px) {
    require_finite("pan: dx_px", dx_px);
    require_finite("pan: dy_px", dy_px);
    glm::dvec3 c = g(center_), e = g(eye_);
    glm::dvec3 f = glm::normalize(c - e);
    glm::dvec3 right = glm::normalize(glm::cross(f, g(up_)));
    glm::dvec3 u = glm::cross(right, f);
    double half_h = projection_ == Projection::Orthographic ? ortho_half_height_
                                                            : glm::length(c - e) * std::tan(fovy_deg_ * kPi / 360.0);
    double per_px = 2 * half_h / height_;
    glm::dvec3 t = -right * dx_px * per_px + u * dy_px * per_px;  // drag right: scene follows the cursor
    require_finite_result("pan", e + t, c + t);
    eye_ = a(e + t);
    center_ = a(c + t);
    fit_near_far();
}

void Camera::zoom(double factor) {
    require_finite("zoom: factor", factor);
    if (!(factor > 0)) throw InvalidInput("zoom: factor must be > 0");
    if (projection_ == Projection::Orthographic) {
        const double h = ortho_half_height_ / factor;
        if (!std::isfinite(h) || !(h > 0)) throw InvalidInput("zoom: factor " + std::to_string(factor) + " leaves no visible height; nothing was changed");
        ortho_half_height_ = h;
    } else {
        glm::dvec3 c = g(center_);
        const glm::dvec3 e = c + (g(eye_) - c) / factor;
        require_finite_result("zoom", e, c);
        if (!(glm::length(c - e) > 0)) throw InvalidInput("zoom: factor " + std::to_string(factor) + " puts the eye on the center; nothing was changed");
        eye_ = a(e);
    }
    fit_near_far();
}

void Camera::set_near_far(double n, double f) {
    require_finite("set_near_far: near", n);
    require_finite("set_near_far: far", f);
    if (!(n > 0 && f > n)) throw InvalidInput("set_near_far: need 0 < near < far");
    near_ = n;
    far_ = f;
}

void Camera::set_viewport(int width, int height) {
    if (width <= 0 || height <= 0) throw InvalidInput("viewport size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
    width_ = width;
    height_ = height;
}

void Camera::fit_near_far() {
    if (!bounds_.valid) return;
    glm::dvec3 lo = g(bounds_.min), hi = g(bounds_.max);
    glm::dvec3 c = 0.5 * (lo + hi);
    double r = std::max(0.5 * glm::length(hi - lo), 1e-9) * 1.05;
    glm::dvec3 f = glm::normalize(g(center_) - g(eye_));
    double d = glm::dot(c - g(eye_), f);  // depth of the bounds' center
    far_ = std::max(d + r, r * 1e-3);
    near_ = std::max(d - r, far_ * 1e-4);
}

void Camera::set_eye_separation(double s) {
    if (!(s >= 0) || !std::isfinite(s)) throw InvalidInput("eye_separation must be >= 0, got " + std::to_string(s));
    separation_ = s;
}

void Camera::set_focal_distance(double d) {
    if (d == 0) {
        focal_ = -1;
        return;
    }
    if (!(d > 0) || !std::isfinite(d)) throw InvalidInput("focal_distance must be > 0 (0: the distance to the center), got " + std::to_string(d));
    focal_ = d;
}

double Camera::focal_distance() const { return focal_ > 0 ? focal_ : glm::length(g(center_) - g(eye_)); }

double Camera::eye_separation() const {
    if (separation_ >= 0) return separation_;
    return projection_ == Projection::OffAxis ? 0.065 : focal_distance() / 30.0;
}

Vec3 Camera::room_eye() const {
    if (active_eye_ == Eye::Center) return tracked_eye_;
    glm::dvec3 axis = eye_axis_ ? g(*eye_axis_) : g(screen_frame(screen_).right);
    return a(g(tracked_eye_) + axis * (eye_sign() * 0.5 * eye_separation()));
}

Mat4 Camera::view_matrix() const {
    if (projection_ == Projection::OffAxis) return view_matrix_for_eye(room_eye());
    glm::dmat4 v = glm::lookAt(g(eye_), g(center_), g(up_));
    if (projection_ == Projection::Perspective && eye_sign() * eye_separation() != 0)  // the eye moves along x: the scene the other way
        v = glm::translate(glm::dmat4(1), glm::dvec3(-eye_sign() * 0.5 * eye_separation(), 0, 0)) * v;
    return to_array(v);
}

Mat4 Camera::projection_matrix() const {
    if (projection_ == Projection::OffAxis) return projection_matrix_for_eye(room_eye());
    double ratio = aspect();
    if (projection_ == Projection::Orthographic) {
        double h = ortho_half_height_, w = h * ratio;
        return cut_to_tile(to_array(glm::ortho(-w, w, -h, h, near_, far_)));
    }
    double shift = -eye_sign() * 0.5 * eye_separation() * near_ / focal_distance();  // the left eye's window moves right
    if (shift == 0) return cut_to_tile(to_array(glm::perspective(fovy_deg_ * kPi / 180.0, ratio, near_, far_)));  // mono, bit for bit
    double top = near_ * std::tan(fovy_deg_ * kPi / 360.0), right = top * ratio;
    return cut_to_tile(to_array(glm::frustum(-right + shift, right + shift, -top, top, near_, far_)));
}

double Camera::aspect() const {
    return tile_.full_width > 0 ? double(tile_.full_width) / double(tile_.full_height) : double(width_) / double(height_);
}

void Camera::set_tile(int full_width, int full_height, int x, int y) {
    if (full_width <= 0 || full_height <= 0)
        throw InvalidInput("set_tile: the full image size must be positive, got " + std::to_string(full_width) + "x" + std::to_string(full_height));
    tile_ = {full_width, full_height, x, y};
}

// Scales and shifts clip x, y so the tile's part of the full image's NDC square fills [-1, 1].
Mat4 Camera::cut_to_tile(const Mat4& p) const {
    if (tile_.full_width <= 0) return p;
    double W = tile_.full_width, H = tile_.full_height;
    double x0 = 2.0 * tile_.x / W - 1.0, x1 = 2.0 * (tile_.x + width_) / W - 1.0;          // NDC x of the tile's columns
    double y1 = 1.0 - 2.0 * tile_.y / H, y0 = 1.0 - 2.0 * (tile_.y + height_) / H;         // NDC y of its rows (y up)
    glm::dmat4 cut(1.0);
    cut[0][0] = 2.0 / (x1 - x0);
    cut[1][1] = 2.0 / (y1 - y0);
    cut[3][0] = -(x1 + x0) / (x1 - x0);
    cut[3][1] = -(y1 + y0) / (y1 - y0);
    return to_array(cut * to_glm(p));
}

Eye parse_eye(const std::string& name) {
    if (name == "center") return Eye::Center;
    if (name == "left") return Eye::Left;
    if (name == "right") return Eye::Right;
    throw InvalidInput("unknown eye '" + name + "' (valid: center, left, right)");
}

const char* eye_name(Eye e) { return e == Eye::Left ? "left" : e == Eye::Right ? "right" : "center"; }

void Camera::off_axis(const Screen& screen, const Vec3& nominal_eye) {
    ScreenFrame f = screen_frame(screen);  // validates
    double d = eye_distance(screen, nominal_eye);
    if (!(d > 0)) throw InvalidInput("off_axis: the nominal eye must be in front of the screen (distance " + std::to_string(d) + ")");
    screen_ = screen;
    nominal_eye_ = tracked_eye_ = nominal_eye;
    eye_axis_.reset();
    // Pan and view_all use the field of view: the screen's, seen from the nominal eye.
    fovy_deg_ = 2 * std::atan(0.5 * f.height / d) * 180.0 / kPi;
    projection_ = Projection::OffAxis;
}

void Camera::set_tracked_eye(const Vec3& room_eye, const std::optional<Vec3>& eye_axis) {
    double d = eye_distance(screen_, room_eye);
    if (!(d > 1e-9)) throw InvalidInput("set_tracked_eye: the eye is not in front of the screen (distance " + std::to_string(d) + ")");
    std::optional<Vec3> axis;
    if (eye_axis) {
        double n = glm::length(g(*eye_axis));
        if (!(n > 1e-12) || !std::isfinite(n)) throw InvalidInput("set_tracked_eye: the eye axis has no direction");
        axis = a(g(*eye_axis) / n);
    }
    tracked_eye_ = room_eye;
    eye_axis_ = axis;
}

Vec3 Camera::tracked_eye_axis() const { return eye_axis_ ? *eye_axis_ : screen_frame(screen_).right; }

Mat4 Camera::world_from_room() const {
    ScreenFrame f = screen_frame(screen_);
    glm::dvec3 c = g(center_), back = g(eye_) - c;
    double dist = glm::length(back);
    back /= dist;
    glm::dvec3 right = glm::normalize(glm::cross(g(up_), back)), upward = glm::cross(back, right);
    double scale = dist / eye_distance(screen_, nominal_eye_);
    // Screen axes onto the camera's right, up and back; the screen center onto the camera's center.
    glm::dmat3 world_axes(right, upward, back), room_axes(g(f.right), g(f.up), g(f.normal));
    glm::dmat3 rot = world_axes * glm::transpose(room_axes);
    glm::dmat4 m(glm::dmat3(rot * scale));
    m[3] = glm::dvec4(c - rot * g(f.center) * scale, 1.0);
    return to_array(m);
}

Mat4 Camera::view_matrix_for_eye(const Vec3& room_eye) const {
    if (projection_ != Projection::OffAxis) return view_matrix();
    return to_array(to_glm(off_axis_view(screen_, room_eye)) * glm::inverse(to_glm(world_from_room())));
}

Mat4 Camera::projection_matrix_for_eye(const Vec3& room_eye) const {
    if (projection_ != Projection::OffAxis) return projection_matrix();
    glm::dmat4 wfr = to_glm(world_from_room());
    double scale = glm::length(glm::dvec3(wfr[0]));
    double n = near_ / scale, f = far_ / scale;
    if (bounds_.valid) {  // fit near/far to the scene as seen from this eye, in room units
        glm::dvec3 lo = g(bounds_.min), hi = g(bounds_.max);
        double r = std::max(0.5 * glm::length(hi - lo), 1e-9) * 1.05 / scale;
        glm::dvec4 c = to_glm(view_matrix_for_eye(room_eye)) * glm::dvec4(0.5 * (lo + hi), 1.0);
        double d = -c.z;
        f = std::max(d + r, r * 1e-3);
        n = std::max(d - r, f * 1e-4);
    }
    return cut_to_tile(off_axis_projection(screen_, room_eye, n, f));
}

Vec3 Camera::project(const Vec3& world) const {
    glm::dvec4 p = to_glm(projection_matrix()) * to_glm(view_matrix()) * glm::dvec4(g(world), 1);
    glm::dvec3 ndc = glm::dvec3(p) / p.w;
    return {(ndc.x * 0.5 + 0.5) * width_, (0.5 - ndc.y * 0.5) * height_, ndc.z * 0.5 + 0.5};
}

Vec3 Camera::unproject(const Vec3& w) const {
    glm::dvec4 ndc(w[0] / width_ * 2 - 1, 1 - w[1] / height_ * 2, w[2] * 2 - 1, 1);
    glm::dvec4 p = glm::inverse(to_glm(projection_matrix()) * to_glm(view_matrix())) * ndc;
    return a(glm::dvec3(p) / p.w);
}

}  // namespace of

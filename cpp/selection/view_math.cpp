#include "openflipper/selection/view_math.h"

#include <charconv>
#include <cmath>
#include <string>

#include "openflipper/core/errors.h"

namespace of::sel {

Mat4 mul(const Mat4& a, const Mat4& b) {
    Mat4 r{};
    for (int c = 0; c < 4; ++c)
        for (int rr = 0; rr < 4; ++rr) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a[k * 4 + rr] * b[c * 4 + k];
            r[c * 4 + rr] = s;
        }
    return r;
}

bool invert(const Mat4& m, Mat4& out) {
    // Gauss-Jordan with partial pivoting on [m | I] (row-major working copy).
    double a[4][8];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            a[r][c] = m[c * 4 + r];
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; ++c) {
        int piv = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
        if (!(std::fabs(a[piv][c]) > 1e-300)) return false;
        if (piv != c)
            for (int k = 0; k < 8; ++k) std::swap(a[c][k], a[piv][k]);
        double inv = 1.0 / a[c][c];
        for (int k = 0; k < 8; ++k) a[c][k] *= inv;
        for (int r = 0; r < 4; ++r) {
            if (r == c) continue;
            double f = a[r][c];
            if (f == 0) continue;
            for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[c * 4 + r] = a[r][c + 4];
    return true;
}

Vec3 transform_point(const Mat4& m, const Vec3& p) {
    double v[4];
    for (int r = 0; r < 4; ++r) v[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    return {v[0] / v[3], v[1] / v[3], v[2] / v[3]};
}

Vec3 transform_vector(const Mat4& m, const Vec3& d) {
    Vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = m[i] * d[0] + m[4 + i] * d[1] + m[8 + i] * d[2];
    return r;
}

void check_view(const ViewParams& v) {
    if (v.width <= 0 || v.height <= 0)
        throw InvalidInput("view has size " + std::to_string(v.width) + "x" + std::to_string(v.height) +
                           "; picking and lasso selection need a view of at least 1x1 pixels");
    for (int i = 0; i < 16; ++i)
        if (!std::isfinite(v.view[i]) || !std::isfinite(v.projection[i]))
            throw InvalidInput("view or projection matrix has non-finite entries");
    Mat4 inv;
    if (!invert(mul(v.projection, v.view), inv)) throw InvalidInput("view-projection matrix is singular");
}

namespace {
std::string number_text(double d) {  // shortest round-trip form; "nan", "inf"
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, end);
}
}  // namespace

void check_window_point(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y))
        throw InvalidInput("window point (" + number_text(x) + ", " + number_text(y) + ") is not finite");
    if (std::abs(x) > kMaxWindowCoordinate || std::abs(y) > kMaxWindowCoordinate)
        throw InvalidInput("window point (" + number_text(x) + ", " + number_text(y) +
                           ") is too far outside any view (coordinates must lie within +-" +
                           number_text(kMaxWindowCoordinate) + " pixels)");
}

namespace {
// Embree takes rays in float: a ray that is not finite there is refused.
const Ray& checked(const Ray& r, const char* what) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(float(r.origin[i])) || !std::isfinite(float(r.direction[i])))
            throw InvalidInput(std::string("the ray ") + what + " is not finite (extreme view, projection or object transform)");
    return r;
}
}  // namespace

Ray window_ray(const ViewParams& v, double x, double y) {
    check_window_point(x, y);
    Mat4 inv;
    invert(mul(v.projection, v.view), inv);
    double nx = 2.0 * x / v.width - 1.0, ny = 1.0 - 2.0 * y / v.height;
    Vec3 a = transform_point(inv, {nx, ny, -1.0});
    Vec3 b = transform_point(inv, {nx, ny, 1.0});
    Ray r{a, {b[0] - a[0], b[1] - a[1], b[2] - a[2]}};
    return checked(r, "through the window point");
}

Ray to_object(const Ray& world, const Mat4& model) {
    Mat4 inv;
    if (!invert(model, inv)) throw InvalidInput("object transform is singular");
    Ray r{transform_point(inv, world.origin), transform_vector(inv, world.direction)};
    return checked(r, "in the object's space");
}

}  // namespace of::sel

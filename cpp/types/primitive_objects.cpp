#include "openflipper/types/primitive_objects.h"

#include <cmath>

#include "openflipper/core/errors.h"

namespace of {

namespace {

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

Vec3 unit(const Vec3& v) {
    double n = norm(v);
    return {v[0] / n, v[1] / n, v[2] / n};
}

Vec3 cross(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

void finite(const Vec3& v, const char* type, const char* what) {
    for (double x : v)
        if (!std::isfinite(x)) throw InvalidInput(std::string(type) + "." + what + " must be finite");
}

void nonzero(const Vec3& v, const char* type, const char* what) {
    finite(v, type, what);
    if (!(norm(v) > 0)) throw InvalidInput(std::string(type) + "." + what + " must not be the zero vector");
}

void positive(double x, const char* type, const char* what) {
    if (!(std::isfinite(x) && x > 0)) throw InvalidInput(std::string(type) + "." + what + " must be finite and positive, got " + std::to_string(x));
}

void in_range(double x, double lo, double hi, const char* type, const char* what) {
    if (!(x > lo && x <= hi))
        throw InvalidInput(std::string(type) + "." + what + " must lie in (" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                           std::to_string(x));
}

BoundingBox box_around(const Vec3& c, double r) {
    BoundingBox b;
    double lo[3] = {c[0] - r, c[1] - r, c[2] - r}, hi[3] = {c[0] + r, c[1] + r, c[2] + r};
    b.extend(lo), b.extend(hi);
    return b;
}

template <class T>
const T& same_type(const DataObject& src) {
    auto* o = dynamic_cast<const T*>(&src);
    if (!o) throw InvalidInput("cannot assign a " + src.type_name() + " to a " + T::kTypeName);
    return *o;
}

}  // namespace

void PlaneObject::validate() const {
    finite(point, "Plane", "point");
    nonzero(normal, "Plane", "normal");
    positive(width, "Plane", "width");
    positive(height, "Plane", "height");
}

BoundingBox PlaneObject::bounding_box() const { return box_around(point, 0.5 * std::hypot(width, height)); }

std::unique_ptr<DataObject> PlaneObject::clone() const {
    auto c = std::make_unique<PlaneObject>();
    copy_base_into(*c);
    c->assign_data(*this);
    return c;
}

void PlaneObject::assign_data(const DataObject& src) {
    auto& o = same_type<PlaneObject>(src);
    point = o.point, normal = o.normal, width = o.width, height = o.height;
}

void SphereObject::validate() const {
    finite(center, "Sphere", "center");
    positive(radius, "Sphere", "radius");
}

BoundingBox SphereObject::bounding_box() const { return box_around(center, radius); }

std::unique_ptr<DataObject> SphereObject::clone() const {
    auto c = std::make_unique<SphereObject>();
    copy_base_into(*c);
    c->assign_data(*this);
    return c;
}

void SphereObject::assign_data(const DataObject& src) {
    auto& o = same_type<SphereObject>(src);
    center = o.center, radius = o.radius;
}

const char* light_kind_name(LightKind k) {
    switch (k) {
        case LightKind::Point: return "point";
        case LightKind::Directional: return "directional";
        case LightKind::Spot: return "spot";
    }
    return "point";
}

LightKind parse_light_kind(const std::string& name) {
    for (LightKind k : {LightKind::Point, LightKind::Directional, LightKind::Spot})
        if (name == light_kind_name(k)) return k;
    throw InvalidInput("Light.kind must be one of point, directional, spot; got '" + name + "'");
}

void LightObject::validate() const {
    finite(position, "Light", "position");
    nonzero(direction, "Light", "direction");
    for (double c : color)
        if (!(c >= 0 && c <= 1)) throw InvalidInput("Light.color components must lie in 0..1");
    if (!(std::isfinite(intensity) && intensity >= 0)) throw InvalidInput("Light.intensity must be finite and >= 0");
    in_range(spot_angle, 0, 90, "Light", "spot_angle");
    if (!(std::isfinite(spot_exponent) && spot_exponent >= 0)) throw InvalidInput("Light.spot_exponent must be finite and >= 0");
}

BoundingBox LightObject::bounding_box() const {
    if (kind == LightKind::Directional) return {};
    return box_around(position, 0);
}

std::unique_ptr<DataObject> LightObject::clone() const {
    auto c = std::make_unique<LightObject>();
    copy_base_into(*c);
    c->assign_data(*this);
    return c;
}

void LightObject::assign_data(const DataObject& src) {
    auto& o = same_type<LightObject>(src);
    kind = o.kind, position = o.position, direction = o.direction, color = o.color;
    intensity = o.intensity, spot_angle = o.spot_angle, spot_exponent = o.spot_exponent;
}

void CameraObject::validate() const {
    finite(position, "Camera", "position");
    finite(target, "Camera", "target");
    nonzero(up, "Camera", "up");
    Vec3 view{target[0] - position[0], target[1] - position[1], target[2] - position[2]};
    if (!(norm(view) > 0)) throw InvalidInput("Camera.target must differ from Camera.position");
    if (!(norm(cross(unit(view), unit(up))) > 1e-9)) throw InvalidInput("Camera.up must not be parallel to the viewing direction");
    in_range(fovy, 0, 179.999, "Camera", "fovy");
    positive(aspect, "Camera", "aspect");
    positive(near_plane, "Camera", "near_plane");
    if (!(std::isfinite(far_plane) && far_plane > near_plane)) throw InvalidInput("Camera.far_plane must be finite and greater than near_plane");
    positive(ortho_height, "Camera", "ortho_height");
}

std::array<Vec3, 8> CameraObject::frustum_corners() const {
    Vec3 f = unit({target[0] - position[0], target[1] - position[1], target[2] - position[2]});
    Vec3 r = unit(cross(f, up));
    Vec3 u = cross(r, f);
    std::array<Vec3, 8> out;
    const double t = std::tan(fovy * 3.14159265358979323846 / 360.0);
    for (int plane = 0; plane < 2; ++plane) {
        double d = plane ? far_plane : near_plane;
        double h = orthographic ? ortho_height / 2 : d * t, w = h * aspect;
        const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 3; ++k) out[size_t(plane * 4 + c)][size_t(k)] = position[size_t(k)] + d * f[size_t(k)] + sx[c] * w * r[size_t(k)] + sy[c] * h * u[size_t(k)];
    }
    return out;
}

BoundingBox CameraObject::bounding_box() const {
    BoundingBox b;
    b.extend(position.data());
    for (auto& c : frustum_corners()) b.extend(c.data());
    return b;
}

std::unique_ptr<DataObject> CameraObject::clone() const {
    auto c = std::make_unique<CameraObject>();
    copy_base_into(*c);
    c->assign_data(*this);
    return c;
}

void CameraObject::assign_data(const DataObject& src) {
    auto& o = same_type<CameraObject>(src);
    position = o.position, target = o.target, up = o.up;
    fovy = o.fovy, aspect = o.aspect, near_plane = o.near_plane, far_plane = o.far_plane;
    orthographic = o.orthographic, ortho_height = o.ortho_height;
}

void CoordsysObject::validate() const { positive(size, "Coordsys", "size"); }

BoundingBox CoordsysObject::bounding_box() const {
    BoundingBox b;
    double o[3] = {0, 0, 0}, e[3] = {size, size, size};
    b.extend(o), b.extend(e);
    return b;
}

std::unique_ptr<DataObject> CoordsysObject::clone() const {
    auto c = std::make_unique<CoordsysObject>();
    copy_base_into(*c);
    c->assign_data(*this);
    return c;
}

void CoordsysObject::assign_data(const DataObject& src) { size = same_type<CoordsysObject>(src).size; }

}  // namespace of

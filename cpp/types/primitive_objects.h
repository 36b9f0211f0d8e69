#pragma once
// Primitive scene objects: Plane, Sphere, Light, Camera and Coordsys. Each
// is a few parameters in object space, placed by the object's transform
// (DataObject::transform), registered by the type_primitives plug-in.
// validate() throws InvalidInput naming the parameter and its bounds.
#include <array>
#include <memory>
#include <string>

#include "openflipper/core/data_object.h"

namespace of {

using Vec3 = std::array<double, 3>;

// A rectangle through `point` with unit `normal`, `width` x `height` wide.
class PlaneObject : public DataObject {
public:
    static constexpr const char* kTypeName = "Plane";
    PlaneObject() : DataObject(kTypeName) {}
    Vec3 point{0, 0, 0}, normal{0, 0, 1};
    double width = 1, height = 1;
    void validate() const;
    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
};

class SphereObject : public DataObject {
public:
    static constexpr const char* kTypeName = "Sphere";
    SphereObject() : DataObject(kTypeName) {}
    Vec3 center{0, 0, 0};
    double radius = 1;
    void validate() const;
    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
};

enum class LightKind { Point, Directional, Spot };
const char* light_kind_name(LightKind k);             // "point", "directional", "spot"
LightKind parse_light_kind(const std::string& name);  // throws InvalidInput listing the kinds

// A light for the renderers: point lights shine from `position`, directional
// ones along `direction`, spots from `position` along `direction` within
// `spot_angle` degrees of it (falloff exponent `spot_exponent`).
class LightObject : public DataObject {
public:
    static constexpr const char* kTypeName = "Light";
    LightObject() : DataObject(kTypeName) {}
    LightKind kind = LightKind::Point;
    Vec3 position{0, 0, 1}, direction{0, 0, -1};
    Vec3 color{1, 1, 1};  // 0..1
    double intensity = 1, spot_angle = 30, spot_exponent = 0;
    void validate() const;
    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
};

// A camera as a scene object (drawn as its frustum; a view can look
// through it): eye `position` looking at `target` with `up`, a vertical
// field of view `fovy` in degrees (or an orthographic `ortho_height`),
// `aspect` = width / height, clip planes `near_plane` < `far_plane`.
class CameraObject : public DataObject {
public:
    static constexpr const char* kTypeName = "Camera";
    CameraObject() : DataObject(kTypeName) {}
    Vec3 position{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
    double fovy = 45, aspect = 4.0 / 3.0, near_plane = 0.1, far_plane = 100;
    bool orthographic = false;
    double ortho_height = 2;
    void validate() const;
    // The eight frustum corners (near then far; bottom-left, bottom-right,
    // top-right, top-left) in object space.
    std::array<Vec3, 8> frustum_corners() const;
    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
};

// A coordinate frame: axes of length `size` along x, y, z of the object's transform.
class CoordsysObject : public DataObject {
public:
    static constexpr const char* kTypeName = "Coordsys";
    CoordsysObject() : DataObject(kTypeName) {}
    double size = 1;
    void validate() const;
    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
};

}  // namespace of

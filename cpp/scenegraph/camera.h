#pragma once
// Camera: perspective or orthographic, OpenGL conventions (right-handed eye
// space looking down -z, clip depth [-1, 1], window depth [0, 1]).
// Pixel coordinates: (0, 0) is the top-left corner, y points down, pixel
// centers lie at +0.5.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "openflipper/core/data_object.h"
#include "openflipper/scenegraph/off_axis.h"

namespace of {

// Which eye a camera's matrices are for (stereo); Center is the mono view.
enum class Eye : uint8_t { Center, Left, Right };

class Camera {
public:
    enum class Projection { Perspective, Orthographic, OffAxis };

    void look_at(const Vec3& eye, const Vec3& center, const Vec3& up);  // keeps projection, refits near/far
    void perspective(double fovy_deg = 45.0);                           // throws InvalidInput outside (0, 180)
    void orthographic();                                                // half height = distance * tan(fovy/2)
    // Frames bbox (whole sphere around it visible), keeping the view direction.
    void view_all(const BoundingBox& bbox);
    void view_all() { view_all(bounds_); }  // frames the scene bounds last set
    // Frames bbox tightly, keeping the view direction and looking at the box's center: the eye
    // comes as close as the projected box's 8 corners allow, so the box just fits the frame on
    // its tighter side, `margin` (a fraction of the frame) left there. Orthographic cameras fit
    // the visible height; head-tracked ones frame as view_all does.
    void view_all_tight(const BoundingBox& bbox, double margin = 0.02);
    void view_all_tight(double margin = 0.02) { view_all_tight(bounds_, margin); }
    void orbit(double yaw_deg, double pitch_deg);  // about center, around up then right
    void pan(double dx_px, double dy_px);          // moves eye and center by pixels at the center's depth
    void zoom(double factor);                      // factor > 1 moves closer / magnifies
    void set_near_far(double near_plane, double far_plane);  // throws InvalidInput unless 0 < near < far
    void set_viewport(int width, int height);      // for aspect and pixel mapping
    // Head-tracked (off-axis) projection: the screen rectangle (room coordinates,
    // e.g. meters) is placed in the world at the camera's center, facing the
    // camera, scaled so that nominal_eye's distance from the screen maps to the
    // camera's distance; the view is the one the tracked eye sees through it.
    // Orbit, pan and zoom keep moving the camera (and the room with it);
    // perspective() or orthographic() switch back. Throws InvalidInput for a
    // degenerate screen or a nominal eye that is not in front of it.
    void off_axis(const Screen& screen, const Vec3& nominal_eye);
    // eye_axis: the direction from the left to the right eye (room coordinates,
    // the tracked head's x axis), for stereo; none: the screen's right axis.
    // Throws InvalidInput unless the eye is in front of the screen, or for an axis of no direction.
    void set_tracked_eye(const Vec3& room_eye, const std::optional<Vec3>& eye_axis = std::nullopt);
    const Vec3& tracked_eye() const { return tracked_eye_; }
    Vec3 tracked_eye_axis() const;
    const Screen& screen() const { return screen_; }
    Mat4 world_from_room() const;  // a rigid motion times a uniform scale
    // The matrices for any eye in room coordinates (stereo: one call per eye);
    // without an off-axis projection they equal view_matrix() / projection_matrix().
    Mat4 view_matrix_for_eye(const Vec3& room_eye) const;
    Mat4 projection_matrix_for_eye(const Vec3& room_eye) const;
    // Stereo with parallel eye axes and asymmetric (off-axis) frusta: each eye
    // sits half the separation to the side along the camera's right axis, and
    // its frustum is sheared so both eyes share the plane at the focal
    // distance (zero parallax there). Perspective cameras: world units,
    // defaults focal = |center - eye|, separation = focal / 30. Head-tracked
    // cameras: the eyes are tracked_eye -+ separation / 2 along the tracked
    // eye axis (else the screen's right axis), in room units (default 0.065). Orthographic cameras have no
    // parallax: both eyes see the center view. Throws InvalidInput for a
    // negative separation or a focal distance <= 0 (0 resets the default).
    void set_eye_separation(double s);
    void set_focal_distance(double d);
    double eye_separation() const;
    double focal_distance() const;
    void reset_stereo() { separation_ = focal_ = -1; }  // the defaults again
    // The eye that view_matrix, projection_matrix, project and unproject are for.
    void set_active_eye(Eye e) { active_eye_ = e; }
    Eye active_eye() const { return active_eye_; }
    // A copy of this camera for one eye.
    Camera for_eye(Eye e) const {
        Camera c = *this;
        c.active_eye_ = e;
        return c;
    }

    // A tile of a larger image (tiled snapshots, display walls): the camera's
    // projection is that of a full_width x full_height viewport, cut to the
    // sub-frustum of the pixels [x, x + width) x [y, y + height) (top-left
    // origin; width and height as set_viewport gives them), so the tiles of
    // an image put together are the image. Throws InvalidInput unless
    // full_width, full_height > 0. clear_tile() ends it.
    void set_tile(int full_width, int full_height, int x, int y);
    void clear_tile() { tile_ = {}; }
    bool is_tile() const { return tile_.full_width > 0; }

    // Scene bounds used to refit near/far on look_at / orbit / zoom.
    void set_scene_bounds(const BoundingBox& bbox) { bounds_ = bbox; }

    Mat4 view_matrix() const;
    Mat4 projection_matrix() const;
    // World -> (x_px, y_px, window depth); and back.
    Vec3 project(const Vec3& world) const;
    Vec3 unproject(const Vec3& window) const;

    const Vec3& eye() const { return eye_; }
    const Vec3& center() const { return center_; }
    const Vec3& up() const { return up_; }
    double fovy_deg() const { return fovy_deg_; }
    double near_plane() const { return near_; }
    double far_plane() const { return far_; }
    double ortho_half_height() const { return ortho_half_height_; }
    Projection projection() const { return projection_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void fit_near_far();
    Vec3 eye_{0, 0, 3}, center_{0, 0, 0}, up_{0, 1, 0};
    double fovy_deg_ = 45.0;
    double near_ = 0.01, far_ = 100.0;
    double ortho_half_height_ = 1.0;
    Projection projection_ = Projection::Perspective;
    int width_ = 1, height_ = 1;
    BoundingBox bounds_;
    Screen screen_;
    Vec3 nominal_eye_{0, 0, 1}, tracked_eye_{0, 0, 1};
    std::optional<Vec3> eye_axis_;  // unit; none: the screen's right
    double separation_ = -1, focal_ = -1;  // < 0: the default
    Eye active_eye_ = Eye::Center;
    struct Tile {
        int full_width = 0, full_height = 0, x = 0, y = 0;
    } tile_;
    double aspect() const;              // the full image's when a tile
    Mat4 cut_to_tile(const Mat4& projection) const;
    double eye_sign() const { return active_eye_ == Eye::Left ? -1.0 : active_eye_ == Eye::Right ? 1.0 : 0.0; }
    Vec3 room_eye() const;  // the active eye of a head-tracked camera
};

// "center", "left", "right"; parse_eye throws InvalidInput listing them.
Eye parse_eye(const std::string& name);
const char* eye_name(Eye e);

}  // namespace of

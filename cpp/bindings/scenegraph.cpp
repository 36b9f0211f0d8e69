// Bindings of the scene graph module: cameras, draw modes, layouts.
#include "openflipper/bindings/bindings.h"
#include "openflipper/scenegraph/camera.h"
#include "openflipper/scenegraph/draw_mode.h"
#include "openflipper/scenegraph/off_axis.h"
#include "openflipper/scenegraph/viewport.h"

namespace of::py_bind {

namespace {
py::array_t<double> mat(const Mat4& m) {
    py::array_t<double> a({4, 4});
    auto r = a.mutable_unchecked<2>();
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) r(row, c) = m[c * 4 + row];
    return a;
}
Vec3 vec3(const py::handle& h) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
    if (!a || a.size() != 3) throw InvalidInput("expected 3 numbers (x, y, z)");
    return {a.at(0), a.at(1), a.at(2)};
}
py::tuple tup(const Vec3& v) { return py::make_tuple(v[0], v[1], v[2]); }
Screen screen(const py::handle& ll, const py::handle& lr, const py::handle& ul) { return Screen{vec3(ll), vec3(lr), vec3(ul)}; }
}  // namespace

py::array_t<double> mat4_to_numpy(const Mat4& m) { return mat(m); }

void bind_scenegraph(py::module_& m) {
    py::class_<Camera, std::shared_ptr<Camera>> cam(m, "Camera", "Perspective or orthographic camera (OpenGL conventions).");
    cam.def(py::init<>())
        .def("look_at", [](Camera& c, py::object eye, py::object center, py::object up) {
            c.look_at(vec3(eye), vec3(center), vec3(up));
        }, py::arg("eye"), py::arg("center"), py::arg("up") = py::make_tuple(0, 1, 0), "Places the camera; refits near/far to the scene.")
        .def("perspective", &Camera::perspective, py::arg("fovy_deg") = 45.0, "Switches to a perspective projection.")
        .def("orthographic", &Camera::orthographic, "Switches to an orthographic projection of the same size at the center.")
        .def("view_all", [](Camera& c) { c.view_all(); }, "Frames the scene bounds (the view sets them), keeping the direction.")
        .def("view_all_tight", [](Camera& c, double margin) { c.view_all_tight(margin); }, py::arg("margin") = 0.02, "Frames bbox tightly: its projected corners just fit the frame, margin left on the tighter side.")
        .def("orbit", &Camera::orbit, py::arg("yaw_deg"), py::arg("pitch_deg") = 0.0, "Rotates the eye about the center.")
        .def("pan", &Camera::pan, py::arg("dx_px"), py::arg("dy_px"), "Moves eye and center by pixels.")
        .def("zoom", &Camera::zoom, py::arg("factor"), "factor > 1 moves closer (magnifies).")
        .def("set_near_far", &Camera::set_near_far, py::arg("near"), py::arg("far"))
        .def("set_viewport", &Camera::set_viewport, py::arg("width"), py::arg("height"), "Pixel size (aspect and pixel mapping).")
        .def("project", [](const Camera& c, py::object p) { auto r = c.project(vec3(p)); return py::make_tuple(r[0], r[1], r[2]); },
             py::arg("point"), "World point -> (x_px, y_px, window depth); (0,0) top-left, y down.")
        .def("unproject", [](const Camera& c, double x, double y, double z) { auto r = c.unproject({x, y, z}); return py::make_tuple(r[0], r[1], r[2]); },
             py::arg("x"), py::arg("y"), py::arg("depth"), "Pixel (top-left origin) + window depth -> world point.")
        .def_property_readonly("view_matrix", [](const Camera& c) { return mat(c.view_matrix()); }, "4x4 float64 (copy).")
        .def_property_readonly("projection_matrix", [](const Camera& c) { return mat(c.projection_matrix()); }, "4x4 float64 (copy).")
        .def_property_readonly("eye", [](const Camera& c) { return py::make_tuple(c.eye()[0], c.eye()[1], c.eye()[2]); })
        .def_property_readonly("center", [](const Camera& c) { return py::make_tuple(c.center()[0], c.center()[1], c.center()[2]); })
        .def_property_readonly("up", [](const Camera& c) { return py::make_tuple(c.up()[0], c.up()[1], c.up()[2]); })
        .def_property_readonly("fovy_deg", &Camera::fovy_deg)
        .def_property_readonly("near", &Camera::near_plane)
        .def_property_readonly("far", &Camera::far_plane)
        .def_property_readonly("width", &Camera::width)
        .def_property_readonly("height", &Camera::height)
        .def_property_readonly("is_orthographic", [](const Camera& c) { return c.projection() == Camera::Projection::Orthographic; })
        .def_property_readonly("ortho_half_height", &Camera::ortho_half_height,
                               "Half the visible height at any depth of an orthographic projection, world units (zoom divides it).")
        .def("off_axis", [](Camera& c, py::object ll, py::object lr, py::object ul, py::object nominal_eye) {
            c.off_axis(screen(ll, lr, ul), vec3(nominal_eye));
        }, py::arg("lower_left"), py::arg("lower_right"), py::arg("upper_left"), py::arg("nominal_eye"),
           "Head-tracked projection through a screen rectangle (room coordinates), placed at the center.")
        .def("set_tracked_eye", [](Camera& c, py::object eye, py::object eye_axis) {
            c.set_tracked_eye(vec3(eye), eye_axis.is_none() ? std::nullopt : std::optional<Vec3>(vec3(eye_axis)));
        }, py::arg("eye"), py::arg("eye_axis") = py::none(),
             "The eye (room coordinates) the off-axis matrices are for; eye_axis: from the left to the right eye "
             "(stereo; default the screen's right axis).")
        .def_property_readonly("tracked_eye_axis", [](const Camera& c) { return tup(c.tracked_eye_axis()); },
                               "The stereo eyes' axis (room coordinates, unit).")
        .def_property_readonly("tracked_eye", [](const Camera& c) { return tup(c.tracked_eye()); })
        .def_property_readonly("is_off_axis", [](const Camera& c) { return c.projection() == Camera::Projection::OffAxis; })
        .def_property_readonly("screen", [](const Camera& c) {
            const Screen& s = c.screen();
            return py::make_tuple(tup(s.lower_left), tup(s.lower_right), tup(s.upper_left));
        }, "(lower_left, lower_right, upper_left) of the off-axis screen, room coordinates.")
        .def_property_readonly("world_from_room", [](const Camera& c) { return mat(c.world_from_room()); },
                               "4x4 float64: room (screen, tracker) coordinates -> world.")
        .def("view_matrix_for_eye", [](const Camera& c, py::object eye) { return mat(c.view_matrix_for_eye(vec3(eye))); },
             py::arg("eye"), "The view matrix for an eye in room coordinates (stereo: once per eye).")
        .def("projection_matrix_for_eye", [](const Camera& c, py::object eye) { return mat(c.projection_matrix_for_eye(vec3(eye))); },
             py::arg("eye"), "The projection matrix for an eye in room coordinates (stereo: once per eye).")
        .def_property("eye_separation", &Camera::eye_separation, &Camera::set_eye_separation,
                      "Stereo: distance between the eyes (world units; room units when head-tracked). Default focal / 30 (0.065 head-tracked).")
        .def_property("focal_distance", &Camera::focal_distance, &Camera::set_focal_distance,
                      "Stereo: distance of the zero-parallax plane (default, or 0: the distance to the center).")
        .def("stereo_view_matrix", [](const Camera& c, const std::string& eye) { return mat(c.for_eye(parse_eye(eye)).view_matrix()); },
             py::arg("eye"), "The view matrix of 'left', 'right' or 'center' (4x4 float64).")
        .def("stereo_projection_matrix", [](const Camera& c, const std::string& eye) { return mat(c.for_eye(parse_eye(eye)).projection_matrix()); },
             py::arg("eye"), "The off-axis projection of 'left', 'right' or 'center' (4x4 float64).");
    m.def("off_axis_view", [](py::object ll, py::object lr, py::object ul, py::object eye) {
        return mat(off_axis_view(screen(ll, lr, ul), vec3(eye)));
    }, py::arg("lower_left"), py::arg("lower_right"), py::arg("upper_left"), py::arg("eye"),
       "Room -> eye space for an eye before a screen (Kooima's generalized perspective projection).");
    m.def("off_axis_projection", [](py::object ll, py::object lr, py::object ul, py::object eye, double n, double f) {
        return mat(off_axis_projection(screen(ll, lr, ul), vec3(eye), n, f));
    }, py::arg("lower_left"), py::arg("lower_right"), py::arg("upper_left"), py::arg("eye"), py::arg("near"), py::arg("far"),
       "The frustum through the screen's corners for the eye, OpenGL clip conventions.");
    m.def("draw_mode_names", &draw_mode_names, "The valid draw mode names (combine with '+').");
    m.def(
        "register_draw_mode", [](const std::string& name) { return uint32_t(register_draw_mode(name)); }, py::arg("name"),
        "Registers a type's own draw mode name (its bit; the same for the same name).");
}

}  // namespace of::py_bind

// WindowView bindings: the `_v` interface of openflipper.view.View on the
// window's view (see window_view.h). Viewport indices are the layout's
// (reading order); a setter repaints the window.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "app_bindings.h"
#include "application.h"
#include "device_input.h"
#include "main_window.h"
#include "openflipper/bindings/frame_stats_dict.h"
#include "openflipper/bindings/tiled_snapshot.h"
#include "openflipper/core/errors.h"
#include "openflipper/render/renderer.h"
#include "openflipper/render/stereo.h"
#include "openflipper/scenegraph/camera.h"
#include "openflipper/scenegraph/draw_mode.h"
#include "viewport_widget.h"
#include "window_view.h"

namespace ofapp {

namespace py = pybind11;

namespace {

ViewportWidget& widget(const WindowView& c) { return c.app->window().viewports(); }

of::Viewport& vp(const WindowView& c, size_t i) {
    ViewportWidget& w = widget(c);
    if (i >= w.count())
        throw of::IndexOutOfRange("viewport " + std::to_string(i) + " no longer exists (the layout has " + std::to_string(w.count()) +
                                  " viewport(s))");
    return w.viewport(i);
}

void changed(const WindowView& c) { widget(c).update(); }

template <class T>
py::array_t<T> image(std::vector<T> px, int h, int w, int channels) {
    std::vector<py::ssize_t> shape{h, w};
    if (channels > 1) shape.push_back(channels);
    py::array_t<T> a(shape);
    std::copy(px.begin(), px.end(), a.mutable_data());
    return a;
}

}  // namespace

void bind_window_view(py::module_& m) {
    py::class_<WindowView>(m, "_WindowView", "The window's view; use of.app.view.")
        .def_property_readonly("width", [](const WindowView& c) { return widget(c).view().width(); })
        .def_property_readonly("height", [](const WindowView& c) { return widget(c).view().height(); })
        .def("resize", [](const WindowView&, int, int) {
            throw py::attribute_error("the app's view has the size of the window's 3D area: set of.app.window.view_size = (w, h) "
                                      "or resize the window with of.app.window.resize(w, h)");
        })
        .def_property("layout", [](const WindowView& c) { return std::string(of::layout_name(widget(c).view().layout())); },
                      [](const WindowView& c, const std::string& l) { c.app->window().set_layout(of::parse_layout(l)); })
        .def_property("samples", [](const WindowView& c) { return widget(c).view().samples(); },
                      [](const WindowView& c, int s) {
                          widget(c).view().set_samples(s);
                          changed(c);
                      })
        .def_property("sorted", [](const WindowView& c) { return widget(c).view().sort_mode == of::SortMode::Sorted; },
                      [](const WindowView& c, bool s) { widget(c).view().sort_mode = s ? of::SortMode::Sorted : of::SortMode::Unsorted; })
        .def("n_viewports", [](const WindowView& c) { return widget(c).count(); })
        .def("camera", [](const WindowView& c, size_t i) { return vp(c, i).camera; }, py::arg("viewport") = 0)
        .def("rect", [](const WindowView& c, size_t i) {
            auto& r = vp(c, i).rect;
            return py::make_tuple(r.x, r.y, r.width, r.height);
        }, py::arg("viewport") = 0, "(x, y, width, height) of viewport i in the window's 3D area, device pixels, top-left origin.")
        .def("renderer", [](const WindowView& c, size_t i) { return vp(c, i).renderer; }, py::arg("viewport") = 0)
        .def("set_renderer", [](const WindowView& c, size_t i, const std::string& n) {
            vp(c, i);
            widget(c).view().set_renderer(i, n);
            changed(c);
        })
        .def("draw_mode", [](const WindowView& c, size_t i) { return of::draw_mode_to_string(vp(c, i).draw_mode); }, py::arg("viewport") = 0)
        .def("set_draw_mode", [](const WindowView& c, size_t i, const std::string& n) {
            vp(c, i).draw_mode = of::parse_draw_mode(n);
            changed(c);
        })
        .def("post_processors", [](const WindowView& c, size_t i) { return vp(c, i).post_processors; }, py::arg("viewport") = 0)
        .def("set_post_processors", [](const WindowView& c, size_t i, const std::vector<std::string>& n) {
            vp(c, i);
            widget(c).view().set_post_processors(i, n);
            changed(c);
        })
        .def("background", [](const WindowView& c, size_t i) {
            auto b = vp(c, i).background;
            return py::make_tuple(b[0], b[1], b[2], b[3]);
        }, py::arg("viewport") = 0)
        .def("set_background", [](const WindowView& c, size_t i, std::array<float, 4> col) {
            vp(c, i).background = col;
            changed(c);
        })
        .def("view_all", [](const WindowView& c) { widget(c).view_all(-1); })
        .def("refresh_bounds", [](const WindowView& c) {
            auto b = c.app->cpp_scene().bounding_box();
            for (auto& v : widget(c).view().viewports()) v.camera->set_scene_bounds(b);
        })
        .def("render", [](const WindowView& c) { widget(c).render_now(); }, "Renders the window's viewports now.")
        .def("read_color", [](const WindowView& c) {
            auto& v = widget(c).view();
            return image(v.read_color(), v.height(), v.width(), 4);
        }, "(H, W, 4) uint8 of the last render of the whole 3D area, row 0 at the top.")
        .def("read_depth", [](const WindowView& c) {
            auto& v = widget(c).view();
            return image(v.read_depth(), v.height(), v.width(), 1);
        }, "(H, W) float32 window depth of the last render, 1 = background.")
        .def("render_eye", [](const WindowView& c, const std::string& eye) { widget(c).render_eye(of::parse_eye(eye)); }, py::arg("eye"),
             "Renders every viewport in mono as the eye ('left', 'right', 'center') sees it.")
        .def("render_tiled", [](const WindowView& c, int w, int h, int tile, const std::string& eye, bool depth) -> py::tuple {
            const of::Eye e = of::parse_eye(eye);
            return of::py_bind::tiled_snapshot(w, h, depth, [&](uint8_t* color, float* d) { widget(c).render_tiled(w, h, tile, e, color, d); });
        }, py::arg("width"), py::arg("height"), py::arg("tile") = 0, py::arg("eye") = "center", py::arg("depth") = false,
           "Renders the window's view as a width x height image in tiles of at most `tile` pixels a side (0: the GL limit).")
        .def("max_image_size", [](const WindowView& c) { return widget(c).max_image_size(); },
             "The window's GL context's largest viewport / texture side in pixels.")
        .def("stereo", [](const WindowView& c, size_t i) {
            return widget(c).quad_buffer(i) ? std::string("quad_buffer") : std::string(of::stereo_mode_name(vp(c, i).stereo));
        }, py::arg("viewport") = 0)
        .def("set_stereo", [](const WindowView& c, size_t i, const std::string& mode) {
            if (mode == "quad_buffer") {
                widget(c).set_quad_buffer(i, true);  // logs and throws when the context has no stereo buffers
            } else {
                of::StereoMode parsed = of::parse_stereo_mode(mode);  // a bad name fails before anything changes
                widget(c).set_quad_buffer(i, false);
                vp(c, i).stereo = parsed;
            }
            changed(c);
        })
        .def("quad_buffer_unavailable", [](const WindowView& c) { return widget(c).quad_buffer_unavailable(); },
             "Why the window cannot show quad_buffer stereo ('' when it can).")
        .def("renderer_options", [](const WindowView& c, size_t i) { return vp(c, i).renderer_options; }, py::arg("viewport") = 0)
        .def("set_renderer_options", [](const WindowView& c, size_t i, const std::map<std::string, double>& o) {
            of::Viewport& v = vp(c, i);
            auto renderer = of::create_renderer(v.renderer);
            of::check_renderer_options(*renderer, o);
            v.renderer_options = o;
            changed(c);
        })
        .def("set_pointer", [](const WindowView& c, std::array<double, 3> p, std::array<double, 3> n, double size, std::array<float, 4> color) {
            widget(c).view().set_pointer(p, n, size, color);
            changed(c);
        }, py::arg("position"), py::arg("normal"), py::arg("size"), py::arg("color") = std::array<float, 4>{1, 0.5f, 0, 1})
        .def("clear_pointer", [](const WindowView& c) {
            widget(c).view().clear_pointer();
            changed(c);
        })
        .def("has_pointer", [](const WindowView& c) { return widget(c).view().has_pointer(); })
        .def("set_frustum", [](const WindowView& c, const std::string& name, const of::Camera& cam, std::array<float, 4> color) {
            widget(c).view().set_frustum(name, cam, color);
            changed(c);
        }, py::arg("name"), py::arg("camera"), py::arg("color") = std::array<float, 4>{0, 1, 1, 1})
        .def("remove_overlay", [](const WindowView& c, const std::string& name) {
            widget(c).view().remove_overlay(name);
            changed(c);
        }, py::arg("name"))
        .def("overlay_names", [](const WindowView& c) { return widget(c).view().overlay_names(); })
        .def("stats", [](const WindowView& c) { return of::py_bind::frame_stats_dict(widget(c).view().last_stats()); },
             "Counters of the window's last render (all its viewports).")
        .def("send_input", [](const WindowView& c, const of::InputEvent& e) { deliver_input(*c.app, e); }, py::arg("event"),
             "Delivers an InputEvent to its viewport as Qt mouse / key input (device_input.h).");
}

}  // namespace ofapp

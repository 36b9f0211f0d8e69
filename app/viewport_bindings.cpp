// ViewportCore bindings: the `_v` interface of openflipper.view.View on one
// viewport of the window (see viewport_core.h). Index arguments are the
// View class's viewport index and must be 0: an app view is one viewport.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "app_bindings.h"
#include "application.h"
#include "main_window.h"
#include "openflipper/bindings/frame_stats_dict.h"
#include "openflipper/core/errors.h"
#include "openflipper/render/renderer.h"
#include "openflipper/scenegraph/draw_mode.h"
#include "viewport_core.h"
#include "viewport_widget.h"

namespace ofapp {

namespace py = pybind11;

namespace {

ViewportWidget& widget(const ViewportCore& c) {
    ViewportWidget& w = c.app->window().viewports();
    if (c.index >= w.count())
        throw of::IndexOutOfRange("viewport " + std::to_string(c.index) + " no longer exists (the layout has " + std::to_string(w.count()) +
                                  " viewport(s))");
    return w;
}

of::Viewport& vp(const ViewportCore& c, size_t i) {
    if (i != 0) throw of::IndexOutOfRange("an app view has one viewport (index 0), got " + std::to_string(i));
    return widget(c).viewport(c.index);
}

void changed(const ViewportCore& c) { widget(c).update(); }

}  // namespace

void bind_viewport_core(py::module_& m) {
    py::class_<ViewportCore>(m, "_ViewportCore", "One viewport of the window; use of.app.views[i].")
        .def_property_readonly("index", [](const ViewportCore& c) { return c.index; })
        .def_property_readonly("width", [](const ViewportCore& c) { return vp(c, 0).rect.width; })
        .def_property_readonly("height", [](const ViewportCore& c) { return vp(c, 0).rect.height; })
        .def_property_readonly("layout", [](const ViewportCore&) { return std::string("single"); })
        .def_property("samples", [](const ViewportCore& c) { return widget(c).view().samples(); },
                      [](const ViewportCore& c, int s) {
                          widget(c).view().set_samples(s);
                          changed(c);
                      })
        .def_property("sorted", [](const ViewportCore& c) { return widget(c).view().sort_mode == of::SortMode::Sorted; },
                      [](const ViewportCore& c, bool s) { widget(c).view().sort_mode = s ? of::SortMode::Sorted : of::SortMode::Unsorted; })
        .def("n_viewports", [](const ViewportCore&) { return 1; })
        .def("camera", [](const ViewportCore& c, size_t i) { return vp(c, i).camera; }, py::arg("viewport") = 0)
        .def("rect", [](const ViewportCore& c, size_t i) {
            auto& r = vp(c, i).rect;
            return py::make_tuple(0, 0, r.width, r.height);
        }, py::arg("viewport") = 0)
        .def("window_rect", [](const ViewportCore& c) {
            auto& r = vp(c, 0).rect;
            return py::make_tuple(r.x, r.y, r.width, r.height);
        }, "(x, y, width, height) of this viewport in the window's 3D area, device pixels.")
        .def("renderer", [](const ViewportCore& c, size_t i) { return vp(c, i).renderer; }, py::arg("viewport") = 0)
        .def("set_renderer", [](const ViewportCore& c, size_t i, const std::string& n) {
            vp(c, i);
            widget(c).view().set_renderer(c.index, n);
            changed(c);
        })
        .def("draw_mode", [](const ViewportCore& c, size_t i) { return of::draw_mode_to_string(vp(c, i).draw_mode); }, py::arg("viewport") = 0)
        .def("set_draw_mode", [](const ViewportCore& c, size_t i, const std::string& n) {
            vp(c, i).draw_mode = of::parse_draw_mode(n);
            changed(c);
        })
        .def("post_processors", [](const ViewportCore& c, size_t i) { return vp(c, i).post_processors; }, py::arg("viewport") = 0)
        .def("set_post_processors", [](const ViewportCore& c, size_t i, const std::vector<std::string>& n) {
            vp(c, i);
            widget(c).view().set_post_processors(c.index, n);
            changed(c);
        })
        .def("background", [](const ViewportCore& c, size_t i) {
            auto b = vp(c, i).background;
            return py::make_tuple(b[0], b[1], b[2], b[3]);
        }, py::arg("viewport") = 0)
        .def("set_background", [](const ViewportCore& c, size_t i, std::array<float, 4> col) {
            vp(c, i).background = col;
            changed(c);
        })
        .def("view_all", [](const ViewportCore& c) { widget(c).view_all(int(c.index)); })
        .def("refresh_bounds", [](const ViewportCore& c) {
            auto b = c.app->cpp_scene().bounding_box();
            vp(c, 0).camera->set_scene_bounds(b);
        })
        .def("render", [](const ViewportCore& c) { widget(c).render_now(); }, "Renders the window's viewports now.")
        .def("read_color", [](const ViewportCore& c) {
            int w = 0, h = 0;
            auto px = widget(c).read_color(c.index, w, h);
            py::array_t<uint8_t> a({h, w, 4});
            std::copy(px.begin(), px.end(), a.mutable_data());
            return a;
        })
        .def("read_depth", [](const ViewportCore& c) {
            int w = 0, h = 0;
            auto px = widget(c).read_depth(c.index, w, h);
            py::array_t<float> a({h, w});
            std::copy(px.begin(), px.end(), a.mutable_data());
            return a;
        })
        .def("stats", [](const ViewportCore& c) { return of::py_bind::frame_stats_dict(widget(c).view().last_stats()); },
             "Counters of the window's last render (all its viewports).");
}

}  // namespace ofapp

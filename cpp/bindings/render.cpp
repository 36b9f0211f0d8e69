// Bindings of the render module: views, snapshots, renderer and
// post-processor registries, GPU buffer statistics. Creating a view loads
// nothing; the GL context is created on the first render.
#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/frame_stats_dict.h"
#include "openflipper/bindings/tiled_snapshot.h"
#include "openflipper/core/scene.h"
#include "openflipper/render/context.h"
#include "openflipper/render/view.h"
#include "openflipper/scenegraph/camera.h"

namespace of::py_bind {

void bind_image(py::module_& m);  // image.cpp

namespace {

struct PyView {
    std::shared_ptr<Scene> scene;
    std::unique_ptr<View> view;
};

class PyPostProcessor : public PostProcessor {
public:
    PyPostProcessor(std::string n, PyObject* f) : name_(std::move(n)), fn_(f) {}
    std::string name() const override { return name_; }
    void process(PostContext& c) override {
        py::gil_scoped_acquire gil;
        py::dict d;
        d["color_texture"] = c.backend.gl_name(c.color);
        d["depth_texture"] = c.backend.gl_name(c.depth);
        d["framebuffer"] = c.backend.gl_framebuffer(c.target);
        d["viewport"] = py::make_tuple(c.x, c.y, c.width, c.height);
        d["gl_viewport"] = py::make_tuple(c.x, c.gl_y, c.width, c.height);
        d["near"] = c.camera.near_plane();
        d["far"] = c.camera.far_plane();
        py::handle callback(fn_);
        callback(d);
    }

private:
    std::string name_;
    PyObject* fn_;  // owned by the registry entry (leaked at exit on purpose: no GIL then)
};

Layout layout_of(const std::string& s) { return parse_layout(s); }

}  // namespace

void bind_render(py::module_& m) {
    bind_image(m);
    py::class_<PyView>(m, "_View", "C++ view; use openflipper.View (scene.view()).")
        .def(py::init([](std::shared_ptr<Scene> scene, int w, int h, const std::string& layout) {
            auto pv = std::make_unique<PyView>();
            pv->scene = scene;
            pv->view = std::make_unique<View>(*scene, w, h, layout_of(layout));
            return pv;
        }), py::arg("scene"), py::arg("width"), py::arg("height"), py::arg("layout") = "single")
        .def_property_readonly("width", [](PyView& v) { return v.view->width(); })
        .def_property_readonly("height", [](PyView& v) { return v.view->height(); })
        .def("resize", [](PyView& v, int w, int h) { v.view->resize(w, h); })
        .def_property("layout", [](PyView& v) { return std::string(layout_name(v.view->layout())); },
                      [](PyView& v, const std::string& s) { v.view->set_layout(layout_of(s)); })
        .def_property("samples", [](PyView& v) { return v.view->samples(); }, [](PyView& v, int s) { v.view->set_samples(s); })
        .def_property("sorted", [](PyView& v) { return v.view->sort_mode == SortMode::Sorted; },
                      [](PyView& v, bool s) { v.view->sort_mode = s ? SortMode::Sorted : SortMode::Unsorted; })
        .def("n_viewports", [](PyView& v) { return v.view->viewports().size(); })
        .def("camera", [](PyView& v, size_t i) { return v.view->viewport(i).camera; }, py::arg("viewport") = 0)
        .def("rect", [](PyView& v, size_t i) {
            auto r = v.view->viewport(i).rect;
            return py::make_tuple(r.x, r.y, r.width, r.height);
        }, py::arg("viewport") = 0)
        .def("renderer", [](PyView& v, size_t i) { return v.view->viewport(i).renderer; }, py::arg("viewport") = 0)
        .def("set_renderer", [](PyView& v, size_t i, const std::string& n) { v.view->set_renderer(i, n); })
        .def("draw_mode", [](PyView& v, size_t i) { return draw_mode_to_string(v.view->viewport(i).draw_mode); }, py::arg("viewport") = 0)
        .def("set_draw_mode", [](PyView& v, size_t i, const std::string& n) { v.view->viewport(i).draw_mode = parse_draw_mode(n); })
        .def("post_processors", [](PyView& v, size_t i) { return v.view->viewport(i).post_processors; }, py::arg("viewport") = 0)
        .def("set_post_processors", [](PyView& v, size_t i, const std::vector<std::string>& n) { v.view->set_post_processors(i, n); })
        .def("renderer_options", [](PyView& v, size_t i) { return v.view->viewport(i).renderer_options; }, py::arg("viewport") = 0)
        .def("set_renderer_options", [](PyView& v, size_t i, const std::map<std::string, double>& o) {
            auto renderer = create_renderer(v.view->viewport(i).renderer);
            check_renderer_options(*renderer, o);
            v.view->viewport(i).renderer_options = o;
        })
        .def("background", [](PyView& v, size_t i) { auto b = v.view->viewport(i).background; return py::make_tuple(b[0], b[1], b[2], b[3]); })
        .def("set_background", [](PyView& v, size_t i, std::array<float, 4> c) { v.view->viewport(i).background = c; })
        .def("view_all", [](PyView& v, bool tight) { v.view->view_all(tight); }, py::arg("tight") = false)
        .def("refresh_bounds", [](PyView& v) {
            auto b = v.scene->bounding_box();
            for (auto& vp : v.view->viewports()) vp.camera->set_scene_bounds(b);
        })
        .def("render", [](PyView& v) { v.view->render(); }, "Renders all viewports (creates the GL context on first use).")
        .def("render_eye", [](PyView& v, const std::string& eye) { v.view->render(parse_eye(eye)); }, py::arg("eye"),
             "Renders every viewport in mono as the eye ('left', 'right', 'center') sees it.")
        .def("render_tiled", [](PyView& v, int w, int h, int tile, const std::string& eye, bool depth) -> py::tuple {
            const Eye e = parse_eye(eye);
            return py_bind::tiled_snapshot(w, h, depth, [&](uint8_t* color, float* d) { v.view->render_tiled(w, h, tile, e, color, d); });
        }, py::arg("width"), py::arg("height"), py::arg("tile") = 0, py::arg("eye") = "center", py::arg("depth") = false,
           "Renders the view as a width x height image in tiles of at most `tile` pixels a side (0: the GL limit): (color, depth or None).")
        .def("max_image_size", [](PyView&) { return render_context().backend.max_viewport_dim(); },
             "The GL context's largest viewport / texture side in pixels (creates the context).")
        .def("stereo", [](PyView& v, size_t i) { return std::string(stereo_mode_name(v.view->viewport(i).stereo)); }, py::arg("viewport") = 0)
        .def("set_stereo", [](PyView& v, size_t i, const std::string& mode) { v.view->viewport(i).stereo = parse_stereo_mode(mode); })
        .def("read_color", [](PyView& v) {
            py::array_t<uint8_t> a({v.view->height(), v.view->width(), 4});
            uint8_t* out = a.mutable_data();
            py::gil_scoped_release unlocked;
            v.view->read_color(out);
            return a;
        }, "(H, W, 4) uint8 copy of the last render, row 0 at the top.")
        .def("read_depth", [](PyView& v) {
            py::array_t<float> a({v.view->height(), v.view->width()});
            float* out = a.mutable_data();
            py::gil_scoped_release unlocked;
            v.view->read_depth(out);
            return a;
        }, "(H, W) float32 copy of the window depth, 1 = background.")
        .def("stats", [](PyView& v) { return frame_stats_dict(v.view->last_stats()); })
        .def("set_frustum", [](PyView& v, const std::string& name, const Camera& cam, std::array<float, 4> color) {
            v.view->set_frustum(name, cam, color);
        }, py::arg("name"), py::arg("camera"), py::arg("color") = std::array<float, 4>{0, 1, 1, 1},
           "Draws camera's view volume as a named overlay in every viewport (a copy of the camera is kept).")
        .def("remove_overlay", [](PyView& v, const std::string& name) { v.view->remove_overlay(name); }, py::arg("name"))
        .def("set_pointer", [](PyView& v, std::array<double, 3> p, std::array<double, 3> n, double size, std::array<float, 4> color) {
            v.view->set_pointer(p, n, size, color);
        }, py::arg("position"), py::arg("normal"), py::arg("size"), py::arg("color") = std::array<float, 4>{1, 0.5f, 0, 1},
           "Draws the 3D pointer (a ring normal to `normal` and the normal) at position in every viewport.")
        .def("clear_pointer", [](PyView& v) { v.view->clear_pointer(); })
        .def("has_pointer", [](PyView& v) { return v.view->has_pointer(); })
        .def("overlay_names", [](PyView& v) { return v.view->overlay_names(); });

    m.def("renderer_names", &renderer_names, "Renderers offered: registered (after plug-ins are loaded) and runnable on the GL context.");
    m.def("refused_renderers", &refused_renderers,
          "Renderers registered that the GL context cannot run: {name: why} (known from the first render on).");
    m.def("post_processor_names", &post_processor_names, "Registered post-processors.");
    m.def("register_post_processor", [](const std::string& name, py::function fn) {
        PyObject* f = fn.inc_ref().ptr();  // never released: the registry may outlive the interpreter
        register_post_processor(name, [name, f]() -> std::unique_ptr<PostProcessor> { return std::make_unique<PyPostProcessor>(name, f); });
    }, py::arg("name"), py::arg("callback"), "Registers fn(info: dict) called with the GL context current and the output framebuffer bound.");
    m.def("unregister_post_processor", &unregister_post_processor);
    m.def("render_context_info", []() {
        RenderContext& c = render_context();
        py::dict d;
        d["description"] = c.backend.description();
        d["gl_version"] = c.backend.gl_version();
        d["max_viewport_dim"] = c.backend.max_viewport_dim();
        d["programs_compiled"] = c.backend.stats().programs_compiled;
        d["bytes_uploaded"] = c.backend.stats().bytes_uploaded;
        d["shader_cache_size"] = c.shaders.size();
        return d;
    }, "Creates the GL context if needed; returns its description and counters.");
    m.def("gpu_upload_bytes", [](DataObject& obj) { return render_context().buffers.last_upload_bytes(obj); }, py::arg("obj"),
          "Bytes the last GPU update of obj uploaded (0 when nothing was stale).");
    m.def("gpu_index_stats", [](DataObject& obj) {
        auto s = render_context().buffers.index_stats(obj);
        py::dict d;
        d["acmr_before"] = s.acmr_before;
        d["acmr_after"] = s.acmr_after;
        return d;
    }, py::arg("obj"));
    m.def("gpu_triangle_faces", [](DataObject& obj) {
        std::vector<uint32_t> t = render_context().buffers.triangle_faces(obj);
        py::array_t<uint32_t> a(py::ssize_t(t.size()));
        std::copy(t.begin(), t.end(), a.mutable_data());
        return a;
    }, py::arg("obj"), "Drawn triangle -> face of obj in the uploaded order (empty before its first render).");
    m.def("gpu_update", [](DataObject& obj) {
        auto& c = render_context();
        c.backend.make_current();
        c.buffers.geometry(obj);
        return c.buffers.last_upload_bytes(obj);
    }, py::arg("obj"), "Brings obj's GPU buffers up to date; returns the bytes uploaded.");
    m.def("gpu_background_optimize", [](bool on) { render_context().buffers.set_background_optimize(on); }, py::arg("on"),
          "The overdraw step of index optimization in the background (default False): the first frames draw the "
          "vertex-cache order, a later frame the final one; False: each upload makes the final order before drawing.");
    m.def("gpu_finish", [](DataObject& obj) {
        auto& c = render_context();
        c.backend.make_current();
        py::gil_scoped_release unlocked;
        c.buffers.finish_background(obj);
    }, py::arg("obj"), "Waits for obj's background GPU work (index optimization) and takes it in: its buffers are final.");
    m.def("gl_state", []() {
        auto s = render_context().backend.query_state();
        py::dict d;
        for (size_t i = 0; i < s.names.size(); ++i) d[py::str(s.names[i])] = s.values[i];
        return d;
    }, "The GL state the renderers must restore (for tests).");
}

}  // namespace of::py_bind

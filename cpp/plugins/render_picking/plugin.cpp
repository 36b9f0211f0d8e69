// render_picking: implements "Renderer" (OpenGL 3.3 core). Two id renderers
// for GPU picking: "pick_objects" writes each object's id + 1 as the RGBA8
// color, "pick_faces" the drawn triangle (or point) index + 1; 0 is
// background. Python decodes them (openflipper.gpu_pick) and maps drawn
// triangles back to faces through the GPU cache's triangle order. The
// images are id buffers, not pictures: alpha holds the id's top byte (0
// for ids below 2^24 - 1), so written as PNGs they look empty.
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/renderer.h"
#include "openflipper/render/shader_gen.h"

namespace {

// 32-bit id -> RGBA8, exact: unorm8 stores k / 255 as k.
constexpr const char* kEncode = "vec4(float(id & 255u), float((id >> 8) & 255u), float((id >> 16) & 255u), float(id >> 24)) / 255.0";

class PickRenderer : public of::Renderer {
public:
    explicit PickRenderer(bool faces) : faces_(faces) {}
    std::string name() const override { return faces_ ? "pick_faces" : "pick_objects"; }
    int required_gl_version() const override { return 33; }

protected:
    void customize(of::RenderObject& ro) override {
        // Only surfaces and point clouds of data objects are pickable; lines, overlays and helpers are not drawn.
        bool pickable = ro.object_id >= 0 && ro.state.color_write && ro.layer == of::Layer::Scene &&
                        (ro.primitive == of::Primitive::Triangles || ro.primitive == of::Primitive::Points);
        if (!pickable) {
            ro.count = 0;
            return;
        }
        bool points = ro.shader.points;
        ro.shader = of::ShaderDesc{};
        ro.shader.shading = "unlit";
        ro.shader.points = points;
        ro.shader.modifiers = {faces_ ? "pick_primitive_id" : "pick_object_id"};
        ro.face_data = ro.face_selection = {};
        ro.attribs.resize(1);  // positions only
        ro.state.blend = false;
        ro.state.depth_write = true;  // translucent objects are picked like opaque ones
        ro.translucent = false;
        uint32_t id = uint32_t(ro.object_id) + 1u;
        ro.uniforms["u_pick_id"] = {float(id & 255u) / 255.0f, float((id >> 8) & 255u) / 255.0f, float((id >> 16) & 255u) / 255.0f,
                                    float(id >> 24) / 255.0f};
    }

private:
    bool faces_;
};

void init(of::PluginContext& ctx) {
    ctx.info().description = "GPU picking: object and primitive ids rendered as colors";
    ctx.info().interfaces = {"Renderer"};
    std::string primitive_end = std::string("    { uint id = uint(gl_PrimitiveID) + 1u; frag_color = ") + kEncode + "; }\n";
    of::register_shader_modifier({"pick_primitive_id", "", "", "", "", "", primitive_end, ""});
    of::register_shader_modifier({"pick_object_id", "", "", "", "uniform vec4 u_pick_id;\n", "", "    frag_color = u_pick_id;\n", ""});
    of::register_renderer("pick_objects", [] { return std::make_unique<PickRenderer>(false); });
    of::register_renderer("pick_faces", [] { return std::make_unique<PickRenderer>(true); });
    ctx.on_shutdown([] {
        of::unregister_renderer("pick_objects");
        of::unregister_renderer("pick_faces");
    });
}

}  // namespace

OF_PLUGIN(init)

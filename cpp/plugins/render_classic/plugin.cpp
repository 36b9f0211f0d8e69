// render_classic: implements "Renderer" (OpenGL 4.3 core). The classical
// path: every node draws itself right away for the view's draw modes, in
// scene-graph order, without collecting or sorting.
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/renderer.h"

namespace {

class ClassicRenderer : public of::Renderer {
public:
    std::string name() const override { return "classic"; }
    void render(of::Frame& f) override {
        f.backend.save_state();
        collect(f, /*classic=*/true);
        f.backend.restore_state();
    }
};

void init(of::PluginContext& ctx) {
    ctx.info().description = "Classic renderer: nodes draw themselves in traversal order";
    ctx.info().interfaces = {"Renderer"};
    of::register_renderer("classic", [] { return std::make_unique<ClassicRenderer>(); });
    ctx.on_shutdown([] { of::unregister_renderer("classic"); });
}

}  // namespace

OF_PLUGIN(init)

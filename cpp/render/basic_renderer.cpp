#include "openflipper/render/basic_renderer.h"

namespace of {

namespace {

class BasicRenderer final : public Renderer {
public:
    std::string name() const override { return kBasicRenderer; }
    int required_gl_version() const override { return 33; }

protected:
    void customize(RenderObject& ro) override {
        ro.shader.face_data = ro.shader.face_colors = ro.shader.selection = false;  // GLSL 3.30: no storage buffers
        ro.face_data = ro.face_selection = {};
    }
};

}  // namespace

std::unique_ptr<Renderer> make_basic_renderer() { return std::make_unique<BasicRenderer>(); }

}  // namespace of

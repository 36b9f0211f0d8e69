#include "openflipper/render/pass_targets.h"

#include <map>
#include <mutex>

namespace of {

namespace {

struct Slot {
    Backend* backend = nullptr;
    int width = 0, height = 0;
    std::vector<TextureFormat> formats;
    TargetHandle target;
};

}  // namespace

TargetHandle pass_target(Backend& b, const std::string& name, int width, int height, const std::vector<TextureFormat>& formats) {
    static std::mutex mutex;
    static std::map<std::string, Slot> slots;  // guarded by mutex; the targets live as long as the render context
    std::lock_guard lock(mutex);
    Slot& s = slots[name];
    if (s.backend == &b && s.width == width && s.height == height && s.formats == formats) return s.target;
    if (s.backend == &b && s.target.valid()) b.destroy_target(s.target);
    s = {&b, width, height, formats, b.create_pass_target(width, height, formats)};
    return s.target;
}

const char* const kFullscreenVertex = R"(#version 330 core
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

ProgramHandle fullscreen_program(Backend& b, ShaderCache& shaders, const std::string& key, const std::string& fragment, int samplers) {
    ProgramHandle p = shaders.get_custom(key, kFullscreenVertex, fragment);
    b.use_program(p);
    for (int i = 0; i < samplers; ++i) b.set_uniform_int(("u_tex" + std::to_string(i)).c_str(), i);
    return p;
}

}  // namespace of

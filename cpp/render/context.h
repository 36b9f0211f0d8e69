#pragma once
// The process-wide render context: the GL backend (created lazily on the
// first render by loading libof_render_gl, which brings EGL/epoxy), its
// shader cache and GPU buffer cache. Throws std::runtime_error naming the
// missing Debian package when EGL is unusable.
#include "openflipper/render/backend.h"
#include "openflipper/render/gpu_cache.h"
#include "openflipper/render/shader_cache.h"

namespace of {

struct RenderContext {
    Backend& backend;
    ShaderCache& shaders;
    GpuCache& buffers;
};

RenderContext& render_context();      // creates the GL context on first use
bool render_context_exists();

}  // namespace of

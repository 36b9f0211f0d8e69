#pragma once
// The process-wide render context: the GL backend (created lazily on the
// first render by loading libof_render_gl, which brings EGL/epoxy), its
// shader cache and GPU buffer cache. Throws std::runtime_error naming the
// missing Debian package when EGL is unusable.
//
// Headless by default (an EGL context of our own). The desktop app instead
// hands over its window's context with use_external_context() before the
// first render; the same backend and renderers then draw on it.
#include <functional>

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
bool render_context_exists();         // false again after release_external_context()

// Renders on a context someone else owns: make_current makes it current on
// the calling thread and is called before each use. Must come before the
// first render_context(); throws std::logic_error otherwise.
void use_external_context(std::function<void()> make_current);
// The owner's context is about to be destroyed: later render_context()
// calls throw std::runtime_error and render_context_exists() is false, so
// views destroyed afterwards touch no GL. The GL objects die with the context.
void release_external_context();

}  // namespace of

#include "openflipper/render/context.h"

#include <dlfcn.h>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "openflipper/core/logger.h"

namespace of {
namespace {

struct Holder {
    std::unique_ptr<Backend> backend;
    std::unique_ptr<ShaderCache> shaders;
    std::unique_ptr<GpuCache> buffers;
    std::unique_ptr<RenderContext> ctx;
};
std::mutex g_mutex;
Holder* g_holder = nullptr;  // never destroyed: GL teardown at exit races with driver unload

std::string library_dir() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&render_context), &info) && info.dli_fname) {
        std::string p = info.dli_fname;
        auto slash = p.rfind('/');
        return slash == std::string::npos ? "." : p.substr(0, slash);
    }
    return ".";
}

}  // namespace

bool render_context_exists() {
    std::lock_guard<std::mutex> l(g_mutex);
    return g_holder != nullptr;
}

RenderContext& render_context() {
    std::lock_guard<std::mutex> l(g_mutex);
    if (g_holder) {
        g_holder->backend->make_current();
        return *g_holder->ctx;
    }
    std::string path = library_dir() + "/libof_render_gl.so";
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        throw std::runtime_error(std::string("cannot load the OpenGL backend ") + path + ": " + dlerror() +
                                 " (Debian packages: libepoxy0, libegl1, libegl-mesa0 for headless Mesa llvmpipe)");
    }
    using Create = Backend* (*)(char*, int);
    auto create = reinterpret_cast<Create>(dlsym(lib, "openflipper_create_gl_backend"));
    if (!create) throw std::runtime_error("libof_render_gl.so lacks openflipper_create_gl_backend");
    char err[1024] = {0};
    Backend* b = create(err, sizeof err);
    if (!b) throw std::runtime_error(std::string("no usable OpenGL context: ") + err);
    auto* h = new Holder;
    h->backend.reset(b);
    h->shaders = std::make_unique<ShaderCache>(*b);
    h->buffers = std::make_unique<GpuCache>(*b);
    h->ctx.reset(new RenderContext{*b, *h->shaders, *h->buffers});
    g_holder = h;
    log().info("render", "OpenGL context: " + b->description());
    return *h->ctx;
}

}  // namespace of

#include "openflipper/render/context.h"

#include <dlfcn.h>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "openflipper/core/logger.h"
#include "openflipper/render/renderer.h"

namespace of {
namespace {

struct Holder {
    std::unique_ptr<Backend> backend;
    std::unique_ptr<ShaderCache> shaders;
    std::unique_ptr<GpuCache> buffers;
    std::unique_ptr<RenderContext> ctx;
    std::function<void()> make_current;  // set for an external (the app's) context
    bool released = false;               // the external context is gone
};
std::mutex g_mutex;
Holder* g_holder = nullptr;  // never destroyed: GL teardown at exit races with driver unload
std::function<void()> g_external;  // use_external_context() before the first render

void make_current_locked(Holder& h) {
    if (h.released) throw std::runtime_error("the render context belonged to the app's window, which is closed");
    if (h.make_current) h.make_current();
    else h.backend->make_current();
}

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
    return g_holder != nullptr && !g_holder->released;
}

void use_external_context(std::function<void()> make_current) {
    std::lock_guard<std::mutex> l(g_mutex);
    if (g_holder) throw std::logic_error("use_external_context: a render context already exists");
    g_external = std::move(make_current);
}

void release_external_context() {
    std::lock_guard<std::mutex> l(g_mutex);
    if (g_holder && g_holder->make_current) g_holder->released = true;
    g_external = nullptr;
}

RenderContext& render_context() {
    std::lock_guard<std::mutex> l(g_mutex);
    if (g_holder) {
        make_current_locked(*g_holder);
        return *g_holder->ctx;
    }
    std::string path = library_dir() + "/libof_render_gl.so";
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        throw std::runtime_error(std::string("cannot load the OpenGL backend ") + path + ": " + dlerror() +
                                 " (Debian packages: libepoxy0, libegl1, libegl-mesa0 for headless Mesa llvmpipe)");
    }
    // An external context must be current while the backend queries it.
    if (g_external) g_external();
    const char* entry = g_external ? "openflipper_create_gl_backend_on_current" : "openflipper_create_gl_backend";
    using Create = Backend* (*)(char*, int);
    auto create = reinterpret_cast<Create>(dlsym(lib, entry));
    if (!create) throw std::runtime_error(std::string("libof_render_gl.so lacks ") + entry);
    char err[1024] = {0};
    Backend* b = create(err, sizeof err);
    if (!b) throw std::runtime_error(std::string("no usable OpenGL context: ") + err);
    auto* h = new Holder;
    h->backend.reset(b);
    h->shaders = std::make_unique<ShaderCache>(*b);
    h->buffers = std::make_unique<GpuCache>(*b);
    h->ctx.reset(new RenderContext{*b, *h->shaders, *h->buffers});
    h->make_current = std::move(g_external);
    g_holder = h;
    log().info("render", "OpenGL context: " + b->description());
    set_context_gl(b->gl_version(), b->description());  // refuses the renderers it cannot run
    return *h->ctx;
}

}  // namespace of

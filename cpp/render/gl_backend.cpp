// The OpenGL backend and the headless EGL context (libof_render_gl, loaded
// lazily by context.cpp so that importing openflipper loads no GL).
// GL functions come through libepoxy, so the same code runs in Qt contexts:
// openflipper_create_gl_backend_on_current() adopts the context current on
// the calling thread instead of creating one.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "openflipper/core/logger.h"
#include "openflipper/render/backend.h"

namespace of {
namespace {

std::string egl_error(const char* what) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (EGL error 0x%x)", eglGetError());
    return std::string(what) + buf;
}

EGLDisplay open_display() {
    // OPENFLIPPER_EGL_DEVICE: index into the devices EGL reports (device platform).
    const char* want = std::getenv("OPENFLIPPER_EGL_DEVICE");
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration") &&
        epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[16];
        EGLint n = 0;
        if (eglQueryDevicesEXT(16, devices, &n) && n > 0) {
            int pick = want ? std::atoi(want) : 0;
            if (pick < 0 || pick >= n)
                throw std::runtime_error("OPENFLIPPER_EGL_DEVICE=" + std::string(want) + " but EGL has " + std::to_string(n) + " device(s)");
            if (want || n > 0) {
                EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[pick], nullptr);
                if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
            }
        }
    }
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    throw std::runtime_error(egl_error("no usable EGL display: install an EGL driver (Debian: libegl1 and libegl-mesa0 for Mesa's llvmpipe, or the GPU vendor's EGL)"));
}

// Attribute locations render objects use: 0 position, 1 normal, 2 color, 3 texture coordinates, 4 and up modifiers' own.
constexpr int kMaxAttribs = 8;

class GlBackend : public Backend {
public:
    // own_context: create a headless EGL context; otherwise use the one current now (the app's).
    explicit GlBackend(bool own_context) {
        if (own_context) create_egl_context();
        version_ = epoxy_gl_version();
        if (version_ < 33) throw std::runtime_error("the current OpenGL context is version " + std::to_string(version_) + ", 3.3 core is needed");
        description_ = std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + " / " +
                       reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        GLint dims[2] = {0, 0};
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
        GLint tex = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &tex);
        max_dim_ = std::min(dims[0], std::min(dims[1], tex));
        glGenVertexArrays(1, &vao_);
        // OPENFLIPPER_GL_NO_PACK_INVERT=1 takes the other read-back path (tests use it on Mesa).
        const char* no_invert = std::getenv("OPENFLIPPER_GL_NO_PACK_INVERT");
        pack_invert_ = epoxy_has_gl_extension("GL_MESA_pack_invert") && !(no_invert && *no_invert == '1');
    }

    void create_egl_context() {
        display_ = open_display();
        if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(egl_error("eglBindAPI(OpenGL) failed (Debian: libegl-mesa0)"));
        EGLint cfg_attr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig cfg = nullptr;
        EGLint n = 0;
        if (!eglChooseConfig(display_, cfg_attr, &cfg, 1, &n) || n == 0) {
            EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            if (!eglChooseConfig(display_, any, &cfg, 1, &n) || n == 0) cfg = nullptr;
        }
        EGLint ctx_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                             EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context_ = eglCreateContext(display_, cfg, EGL_NO_CONTEXT, ctx_attr);
        if (context_ == EGL_NO_CONTEXT) {
            EGLint ctx33[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
            context_ = eglCreateContext(display_, cfg, EGL_NO_CONTEXT, ctx33);
        }
        if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(egl_error("cannot create an OpenGL 3.3 core context through EGL"));
        make_current();
    }

    std::string description() const override { return description_; }
    int gl_version() const override { return version_; }
    int max_viewport_dim() const override { return max_dim_; }
    void make_current() override {
        if (context_ == EGL_NO_CONTEXT) return;  // an external context: its owner makes it current
        if (eglGetCurrentContext() != context_ && !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw std::runtime_error(egl_error("eglMakeCurrent failed (surfaceless contexts need EGL_KHR_surfaceless_context)"));
    }

    BufferHandle create_buffer() override {
        GLuint b = 0;
        glGenBuffers(1, &b);
        return {b};
    }
    void upload(BufferHandle b, const void* data, size_t bytes) override {
        glBindBuffer(GL_COPY_WRITE_BUFFER, b.id);
        glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
        glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
        stats_.bytes_uploaded += bytes;
    }
    void upload_sub(BufferHandle b, size_t offset, const void* data, size_t bytes) override {
        glBindBuffer(GL_COPY_WRITE_BUFFER, b.id);
        glBufferSubData(GL_COPY_WRITE_BUFFER, GLintptr(offset), GLsizeiptr(bytes), data);
        glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
        stats_.bytes_uploaded += bytes;
    }
    void destroy_buffer(BufferHandle b) override {
        GLuint id = b.id;
        glDeleteBuffers(1, &id);
    }
    TextureHandle create_texture(int w, int h, const uint8_t* rgba) override {
        // GL's first row is the bottom one: upload bottom-up so (0, 0) samples the image's bottom-left.
        std::vector<uint8_t> flipped(size_t(w) * size_t(h) * 4);
        size_t row = size_t(w) * 4;
        for (int y = 0; y < h; ++y) std::memcpy(&flipped[size_t(y) * row], rgba + size_t(h - 1 - y) * row, row);
        GLint bound = 0, alignment = 4;
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
        GLuint t = 0;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
        glBindTexture(GL_TEXTURE_2D, GLuint(bound));
        stats_.bytes_uploaded += flipped.size();
        return {t};
    }
    void destroy_texture(TextureHandle t) override {
        GLuint id = t.id;
        glDeleteTextures(1, &id);
    }

    ProgramHandle create_program(const std::string& vs, const std::string& fs) override {
        GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
        GLuint p = glCreateProgram();
        glAttachShader(p, v);
        glAttachShader(p, f);
        glLinkProgram(p);
        glDeleteShader(v);
        glDeleteShader(f);
        GLint ok = 0;
        glGetProgramiv(p, GL_LINK_STATUS, &ok);
        if (!ok) {
            char info[4096];
            glGetProgramInfoLog(p, sizeof info, nullptr, info);
            glDeleteProgram(p);
            throw std::runtime_error(std::string("shader link failed: ") + info);
        }
        ++stats_.programs_compiled;
        return {p};
    }
    void use_program(ProgramHandle p) override {
        if (p.id != program_) ++stats_.program_binds;
        program_ = p.id;
        glUseProgram(p.id);
    }
    GLint loc(const char* name) {
        auto key = std::make_pair(program_, std::string(name));
        auto it = locations_.find(key);
        if (it != locations_.end()) return it->second;
        GLint l = glGetUniformLocation(program_, name);
        locations_[key] = l;
        return l;
    }
    void set_uniform(const char* name, const float* v, int comps, int count) override {
        GLint l = loc(name);
        if (l < 0) return;
        switch (comps) {
            case 1: glUniform1fv(l, count, v); break;
            case 2: glUniform2fv(l, count, v); break;
            case 3: glUniform3fv(l, count, v); break;
            case 4: glUniform4fv(l, count, v); break;
            case 9: glUniformMatrix3fv(l, count, GL_FALSE, v); break;
            case 16: glUniformMatrix4fv(l, count, GL_FALSE, v); break;
            default: break;
        }
    }
    void set_uniform_int(const char* name, int v) override {
        GLint l = loc(name);
        if (l >= 0) glUniform1i(l, v);
    }

    void apply_state(const RenderState& s) override {
        if (have_state_ && s == state_) return;
        ++stats_.state_changes;
        have_state_ = true;
        state_ = s;
        s.depth_test ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
        glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
        glDepthFunc(s.depth_func == DepthFunc::Less ? GL_LESS : s.depth_func == DepthFunc::LessEqual ? GL_LEQUAL : GL_ALWAYS);
        set_blend(s.blend, s.blend_func);
        if (s.cull_back) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        } else {
            glDisable(GL_CULL_FACE);
        }
        if (s.polygon_offset) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(s.offset_factor, s.offset_units);
        } else {
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
        glLineWidth(s.line_width);
        GLboolean c = s.color_write ? GL_TRUE : GL_FALSE;
        glColorMask(c, c, c, c);
        glEnable(GL_PROGRAM_POINT_SIZE);
    }

    static void set_blend(bool on, BlendFunc f) {
        if (!on) {
            glDisable(GL_BLEND);
            return;
        }
        glEnable(GL_BLEND);
        switch (f) {
            case BlendFunc::Alpha:  // "over": an opaque background stays opaque
                glBlendEquation(GL_FUNC_ADD);
                glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
                break;
            case BlendFunc::Max:
                glBlendEquation(GL_MAX);
                break;
            case BlendFunc::Add:
                glBlendEquation(GL_FUNC_ADD);
                glBlendFunc(GL_ONE, GL_ONE);
                break;
            case BlendFunc::WeightedOit:
                glBlendEquation(GL_FUNC_ADD);
                glBlendFunci(0, GL_ONE, GL_ONE);
                glBlendFunci(1, GL_ZERO, GL_ONE_MINUS_SRC_COLOR);
                break;
        }
    }

    void draw(const RenderObject& ro) override {
        glBindVertexArray(vao_);
        for (int i = 0; i < kMaxAttribs; ++i) glDisableVertexAttribArray(GLuint(i));
        for (const VertexAttrib& a : ro.attribs) {
            if (!a.buffer.valid()) continue;
            glBindBuffer(GL_ARRAY_BUFFER, a.buffer.id);
            glEnableVertexAttribArray(GLuint(a.location));
            glVertexAttribPointer(GLuint(a.location), a.components, a.normalized_ubyte ? GL_UNSIGNED_BYTE : GL_FLOAT,
                                  a.normalized_ubyte ? GL_TRUE : GL_FALSE, 0, nullptr);
        }
        if (ro.face_data.valid()) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ro.face_data.id);
        if (ro.face_selection.valid()) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, ro.face_selection.id);
        for (size_t i = 0; i < ro.textures.size(); ++i) {
            glActiveTexture(GLenum(GL_TEXTURE0 + i));
            glBindTexture(GL_TEXTURE_2D, ro.textures[i].id);
            ++stats_.texture_binds;
        }
        GLenum mode = ro.primitive == Primitive::Points ? GL_POINTS : ro.primitive == Primitive::Lines ? GL_LINES : GL_TRIANGLES;
        if (ro.index_buffer.valid()) {
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ro.index_buffer.id);
            glDrawElements(mode, GLsizei(ro.count), GL_UNSIGNED_INT, reinterpret_cast<const void*>(size_t(ro.first) * 4));
        } else {
            glDrawArrays(mode, GLint(ro.first), GLsizei(ro.count));
        }
        ++stats_.draw_calls;
    }

    StateSnapshot query_state() override {
        StateSnapshot s;
        auto en = [&](const char* n, GLenum e) {
            s.names.push_back(n);
            s.values.push_back(glIsEnabled(e));
        };
        auto iv = [&](const char* n, GLenum e, int k = 1) {
            GLint v[4] = {0, 0, 0, 0};
            glGetIntegerv(e, v);
            for (int i = 0; i < k; ++i) {
                s.names.push_back(std::string(n) + (k > 1 ? "[" + std::to_string(i) + "]" : ""));
                s.values.push_back(v[i]);
            }
        };
        auto fv = [&](const char* n, GLenum e, int k = 1) {
            GLfloat v[4] = {0, 0, 0, 0};
            glGetFloatv(e, v);
            for (int i = 0; i < k; ++i) {
                s.names.push_back(std::string(n) + (k > 1 ? "[" + std::to_string(i) + "]" : ""));
                s.values.push_back(v[i]);
            }
        };
        en("depth_test", GL_DEPTH_TEST);
        en("blend", GL_BLEND);
        en("cull_face", GL_CULL_FACE);
        en("polygon_offset_fill", GL_POLYGON_OFFSET_FILL);
        en("program_point_size", GL_PROGRAM_POINT_SIZE);
        en("scissor_test", GL_SCISSOR_TEST);
        iv("depth_func", GL_DEPTH_FUNC);
        iv("depth_writemask", GL_DEPTH_WRITEMASK);
        iv("color_writemask", GL_COLOR_WRITEMASK, 4);
        iv("blend_src_rgb", GL_BLEND_SRC_RGB);
        iv("blend_dst_rgb", GL_BLEND_DST_RGB);
        iv("blend_equation_rgb", GL_BLEND_EQUATION_RGB);
        iv("cull_face_mode", GL_CULL_FACE_MODE);
        fv("polygon_offset_factor", GL_POLYGON_OFFSET_FACTOR);
        fv("polygon_offset_units", GL_POLYGON_OFFSET_UNITS);
        fv("line_width", GL_LINE_WIDTH);
        iv("current_program", GL_CURRENT_PROGRAM);
        iv("vertex_array_binding", GL_VERTEX_ARRAY_BINDING);
        iv("array_buffer_binding", GL_ARRAY_BUFFER_BINDING);
        iv("active_texture", GL_ACTIVE_TEXTURE);
        iv("texture_binding_2d", GL_TEXTURE_BINDING_2D);
        iv("shader_storage_buffer_binding", GL_SHADER_STORAGE_BUFFER_BINDING);
        return s;
    }
    void save_state() override {
        saved_ = query_state();
        have_state_ = false;  // the real state may differ from our shadow
    }
    void restore_state() override {
        const auto& v = saved_.values;
        if (v.empty()) return;
        size_t i = 0;
        auto set = [](GLenum e, double on) { on != 0 ? glEnable(e) : glDisable(e); };
        set(GL_DEPTH_TEST, v[i++]);
        set(GL_BLEND, v[i++]);
        set(GL_CULL_FACE, v[i++]);
        set(GL_POLYGON_OFFSET_FILL, v[i++]);
        set(GL_PROGRAM_POINT_SIZE, v[i++]);
        set(GL_SCISSOR_TEST, v[i++]);
        glDepthFunc(GLenum(v[i++]));
        glDepthMask(GLboolean(v[i++]));
        glColorMask(GLboolean(v[i]), GLboolean(v[i + 1]), GLboolean(v[i + 2]), GLboolean(v[i + 3]));
        i += 4;
        GLenum src = GLenum(v[i++]), dst = GLenum(v[i++]);
        glBlendFunc(src, dst);
        glBlendEquation(GLenum(v[i++]));
        glCullFace(GLenum(v[i++]));
        float factor = float(v[i++]), units = float(v[i++]);
        glPolygonOffset(factor, units);
        glLineWidth(float(v[i++]));
        glUseProgram(GLuint(v[i++]));
        program_ = 0;
        glBindVertexArray(GLuint(v[i++]));
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(v[i++]));
        GLenum active = GLenum(v[i++]);
        GLuint tex = GLuint(v[i++]);
        for (GLenum u = 0; u < 4; ++u) {
            glActiveTexture(GL_TEXTURE0 + u);
            glBindTexture(GL_TEXTURE_2D, 0);
        }
        glActiveTexture(active);
        glBindTexture(GL_TEXTURE_2D, tex);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, GLuint(v[i++]));
        have_state_ = false;
    }

    struct Target {
        int w = 0, h = 0, samples = 0;
        std::vector<GLuint> attachments;                // a pass target's color textures (fbo holds them)
        GLuint fbo = 0, color = 0, depth = 0;          // resolved, textures
        GLuint ms_fbo = 0, ms_color = 0, ms_depth = 0;  // multisampled renderbuffers
        GLuint in_fbo = 0, in_color = 0, in_depth = 0;  // post-processing inputs
    };
    TargetHandle create_target(int w, int h, int samples) override {
        GLint max_samples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        if (samples > max_samples) {
            log().warning("render", "samples=" + std::to_string(samples) + " exceeds this driver's maximum of " + std::to_string(max_samples) +
                                        " (" + description_ + "); rendering with " + std::to_string(max_samples));
            samples = max_samples;
        }
        Target t;
        t.w = w;
        t.h = h;
        t.samples = samples;
        make_textures(t.fbo, t.color, t.depth, w, h);
        if (samples > 1) {
            glGenFramebuffers(1, &t.ms_fbo);
            glGenRenderbuffers(1, &t.ms_color);
            glGenRenderbuffers(1, &t.ms_depth);
            glBindRenderbuffer(GL_RENDERBUFFER, t.ms_color);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
            glBindRenderbuffer(GL_RENDERBUFFER, t.ms_depth);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT32F, w, h);
            glBindRenderbuffer(GL_RENDERBUFFER, 0);
            glBindFramebuffer(GL_FRAMEBUFFER, t.ms_fbo);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.ms_color);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.ms_depth);
            check_fbo();
        }
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        uint32_t id = ++next_target_;
        targets_[id] = t;
        return {id};
    }
    void destroy_target(TargetHandle h) override {
        auto it = targets_.find(h.id);
        if (it == targets_.end()) return;
        Target& t = it->second;
        GLuint fbos[] = {t.fbo, t.ms_fbo, t.in_fbo};
        glDeleteFramebuffers(3, fbos);
        GLuint texs[] = {t.color, t.depth, t.in_color, t.in_depth};
        glDeleteTextures(4, texs);
        if (!t.attachments.empty()) glDeleteTextures(GLsizei(t.attachments.size()), t.attachments.data());
        GLuint rbs[] = {t.ms_color, t.ms_depth};
        glDeleteRenderbuffers(2, rbs);
        targets_.erase(it);
    }
    void bind_target(TargetHandle h, int x, int y, int w, int hh) override {
        Target& t = targets_.at(h.id);
        glBindFramebuffer(GL_FRAMEBUFFER, t.ms_fbo ? t.ms_fbo : t.fbo);
        glViewport(x, t.h - y - hh, w, hh);  // GL's origin is bottom-left
        glScissor(x, t.h - y - hh, w, hh);
    }
    void clear(const Vec4f& c) override {
        glEnable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glClearColor(c[0], c[1], c[2], c[3]);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        have_state_ = false;
    }
    void resolve(TargetHandle h, int x, int y, int w, int hh) override {
        Target& t = targets_.at(h.id);
        if (!t.ms_fbo) return;
        int x0 = x, y0 = t.h - y - hh, x1 = x + w, y1 = t.h - y;  // GL rows count from the bottom
        glBindFramebuffer(GL_READ_FRAMEBUFFER, t.ms_fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.fbo);
        glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    void read_color(TargetHandle h, uint8_t* out) override {
        Target& t = targets_.at(h.id);
        read_pixels(t, GL_RGBA, GL_UNSIGNED_BYTE, 1, out, size_t(t.w) * 4);
    }
    void read_depth(TargetHandle h, float* out) override {
        Target& t = targets_.at(h.id);
        read_pixels(t, GL_DEPTH_COMPONENT, GL_FLOAT, 4, out, size_t(t.w) * 4);
    }
    // GL rows count from the bottom; ours from the top. Mesa turns the rows
    // over during the read (GL_MESA_pack_invert); elsewhere they are swapped
    // in place afterwards. Either way the pixels are copied once.
    void read_pixels(const Target& t, GLenum format, GLenum type, int alignment, void* out, size_t row) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
        glPixelStorei(GL_PACK_ALIGNMENT, alignment);
        if (pack_invert_) glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
        glReadPixels(0, 0, t.w, t.h, format, type, out);
        if (pack_invert_) glPixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        if (pack_invert_) return;
        auto* px = static_cast<uint8_t*>(out);
        std::vector<uint8_t> tmp(row);
        for (int y = 0; y < t.h / 2; ++y) {
            uint8_t *a = px + size_t(y) * row, *b = px + size_t(t.h - 1 - y) * row;
            std::memcpy(tmp.data(), a, row);
            std::memcpy(a, b, row);
            std::memcpy(b, tmp.data(), row);
        }
    }
    void begin_post(TargetHandle h, int x, int y, int w, int hh, TextureHandle& color_in, TextureHandle& depth_in) override {
        Target& t = targets_.at(h.id);
        if (!t.in_fbo) make_textures(t.in_fbo, t.in_color, t.in_depth, t.w, t.h);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.in_fbo);
        int gy = t.h - y - hh;
        glBlitFramebuffer(x, gy, x + w, gy + hh, x, gy, x + w, gy + hh, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
        glViewport(x, gy, w, hh);
        color_in = {t.in_color};
        depth_in = {t.in_depth};
    }
    void draw_fullscreen(ProgramHandle p, const std::vector<TextureHandle>& textures) override { fullscreen(p, textures, nullptr); }
    void draw_fullscreen_blended(ProgramHandle p, const std::vector<TextureHandle>& textures, BlendFunc blend) override {
        fullscreen(p, textures, &blend);
    }
    void fullscreen(ProgramHandle p, const std::vector<TextureHandle>& textures, const BlendFunc* blend) {
        use_program(p);
        for (size_t i = 0; i < textures.size(); ++i) {
            glActiveTexture(GLenum(GL_TEXTURE0 + i));
            glBindTexture(GL_TEXTURE_2D, textures[i].id);
        }
        glDisable(GL_DEPTH_TEST);
        set_blend(blend != nullptr, blend ? *blend : BlendFunc::Alpha);
        glDisable(GL_CULL_FACE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glBindVertexArray(vao_);
        for (int i = 0; i < kMaxAttribs; ++i) glDisableVertexAttribArray(GLuint(i));
        glDrawArrays(GL_TRIANGLES, 0, 3);
        ++stats_.draw_calls;
        have_state_ = false;
    }
    TargetHandle create_pass_target(int w, int h, const std::vector<TextureFormat>& formats) override {
        Target t;
        t.w = w;
        t.h = h;
        glGenFramebuffers(1, &t.fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
        std::vector<GLenum> buffers;
        for (TextureFormat f : formats) {
            GLuint tex = 0;
            glGenTextures(1, &tex);
            glBindTexture(GL_TEXTURE_2D, tex);
            GLenum internal = GL_RGBA8, format = GL_RGBA, type = GL_UNSIGNED_BYTE;
            switch (f) {
                case TextureFormat::RGBA8: break;
                case TextureFormat::RGBA16F: internal = GL_RGBA16F, type = GL_FLOAT; break;
                case TextureFormat::RGBA32F: internal = GL_RGBA32F, type = GL_FLOAT; break;
                case TextureFormat::RG32F: internal = GL_RG32F, format = GL_RG, type = GL_FLOAT; break;
                case TextureFormat::R32F: internal = GL_R32F, format = GL_RED, type = GL_FLOAT; break;
            }
            glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), w, h, 0, format, type, nullptr);
            for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_NEAREST);
            GLenum attachment = GL_COLOR_ATTACHMENT0 + GLenum(buffers.size());
            glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, tex, 0);
            buffers.push_back(attachment);
            t.attachments.push_back(tex);
        }
        glBindTexture(GL_TEXTURE_2D, 0);
        glDrawBuffers(GLsizei(buffers.size()), buffers.data());
        check_fbo();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        uint32_t id = ++next_target_;
        targets_[id] = std::move(t);
        return {id};
    }
    TextureHandle pass_texture(TargetHandle h, int i) override { return {targets_.at(h.id).attachments.at(size_t(i))}; }
    TextureHandle target_color(TargetHandle h) override { return {targets_.at(h.id).color}; }
    TextureHandle target_depth(TargetHandle h) override { return {targets_.at(h.id).depth}; }
    void clear_attachments(const std::vector<Vec4f>& values) override {
        glEnable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        for (size_t i = 0; i < values.size(); ++i) glClearBufferfv(GL_COLOR, GLint(i), values[i].data());
        glDisable(GL_SCISSOR_TEST);
        have_state_ = false;
    }
    void begin_samples_query() override {
        if (!query_) glGenQueries(1, &query_);
        glBeginQuery(GL_SAMPLES_PASSED, query_);
    }
    uint64_t end_samples_query() override {
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint64 n = 0;
        glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &n);
        return n;
    }
    uint32_t gl_name(TextureHandle t) const override { return t.id; }
    uint32_t gl_framebuffer(TargetHandle h) const override { return targets_.at(h.id).fbo; }

private:
    static GLuint compile(GLenum type, const std::string& src) {
        GLuint s = glCreateShader(type);
        const char* p = src.c_str();
        glShaderSource(s, 1, &p, nullptr);
        glCompileShader(s);
        GLint ok = 0;
        glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char info[4096];
            glGetShaderInfoLog(s, sizeof info, nullptr, info);
            glDeleteShader(s);
            throw std::runtime_error(std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader compile failed: " + info);
        }
        return s;
    }
    static void check_fbo() {
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("framebuffer incomplete");
    }
    static void make_textures(GLuint& fbo, GLuint& color, GLuint& depth, int w, int h) {
        glGenTextures(1, &color);
        glBindTexture(GL_TEXTURE_2D, color);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_NEAREST);
        glGenTextures(1, &depth);
        glBindTexture(GL_TEXTURE_2D, depth);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, w, h, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
        for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
        check_fbo();
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    int version_ = 0, max_dim_ = 0;
    std::string description_;
    GLuint vao_ = 0, program_ = 0, query_ = 0;
    std::map<std::pair<GLuint, std::string>, GLint> locations_;
    RenderState state_;
    bool have_state_ = false;
    bool pack_invert_ = false;
    StateSnapshot saved_;
    std::map<uint32_t, Target> targets_;
    uint32_t next_target_ = 0;
};

}  // namespace
}  // namespace of

namespace {
of::Backend* create_backend(bool own_context, char* error, int error_size) {
    try {
        return new of::GlBackend(own_context);
    } catch (const std::exception& e) {
        std::snprintf(error, size_t(error_size), "%s", e.what());
        return nullptr;
    }
}
}  // namespace

// A backend on its own headless EGL context.
extern "C" __attribute__((visibility("default"))) of::Backend* openflipper_create_gl_backend(char* error, int error_size) {
    return create_backend(true, error, error_size);
}

// A backend on the context current on this thread (the app's, e.g. Qt's GLX or EGL context).
extern "C" __attribute__((visibility("default"))) of::Backend* openflipper_create_gl_backend_on_current(char* error, int error_size) {
    return create_backend(false, error, error_size);
}

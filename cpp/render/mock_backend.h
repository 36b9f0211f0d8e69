#pragma once
// MockBackend: records what a renderer asks for, so render objects,
// sorting, shader caching and state restore are testable without GL.
#include <map>

#include "openflipper/render/backend.h"

namespace of {

class MockBackend : public Backend {
public:
    std::string description() const override { return "mock"; }
    int gl_version() const override { return version_; }
    int max_viewport_dim() const override { return 16384; }
    void set_gl_version(int v) { version_ = v; }

    BufferHandle create_buffer() override { return {++next_}; }
    void upload(BufferHandle, const void*, size_t bytes) override { stats_.bytes_uploaded += bytes; }
    void upload_sub(BufferHandle, size_t, const void*, size_t bytes) override { stats_.bytes_uploaded += bytes; }
    void destroy_buffer(BufferHandle) override {}
    TextureHandle create_texture(int w, int h, const uint8_t*) override {
        stats_.bytes_uploaded += uint64_t(w) * uint64_t(h) * 4;
        return {++next_};
    }
    void destroy_texture(TextureHandle) override {}
    ProgramHandle create_program(const std::string& vs, const std::string& fs) override;
    void use_program(ProgramHandle p) override;
    void set_uniform(const char*, const float*, int, int) override {}
    void set_uniform_int(const char*, int) override {}
    void apply_state(const RenderState& s) override;
    void draw(const RenderObject& ro) override;
    StateSnapshot query_state() override;
    void save_state() override { saved_ = current_; saved_program_ = program_; }
    void restore_state() override { current_ = saved_; program_ = saved_program_; }
    TargetHandle create_target(int, int, int) override { return {++next_}; }
    void destroy_target(TargetHandle) override {}
    void bind_target(TargetHandle, int, int, int, int) override {}
    void clear(const Vec4f&) override {}
    void resolve(TargetHandle, int, int, int, int) override {}
    void read_color(TargetHandle, uint8_t*) override {}
    void read_depth(TargetHandle, float*) override {}
    void begin_post(TargetHandle, int, int, int, int, TextureHandle& c, TextureHandle& d) override { c = {1}; d = {2}; }
    void draw_fullscreen(ProgramHandle, const std::vector<TextureHandle>&) override { ++stats_.draw_calls; }
    void draw_fullscreen_blended(ProgramHandle, const std::vector<TextureHandle>&, BlendFunc) override { ++stats_.draw_calls; }
    TargetHandle create_pass_target(int, int, const std::vector<TextureFormat>&) override { return {++next_}; }
    TextureHandle pass_texture(TargetHandle t, int i) override { return {t.id * 16 + uint32_t(i)}; }
    TextureHandle target_color(TargetHandle) override { return {1}; }
    TextureHandle target_depth(TargetHandle) override { return {2}; }
    void clear_attachments(const std::vector<Vec4f>&) override {}
    void begin_samples_query() override {}
    uint64_t end_samples_query() override { return 0; }
    uint32_t gl_name(TextureHandle t) const override { return t.id; }
    uint32_t gl_framebuffer(TargetHandle) const override { return 0; }

    std::vector<std::string> draw_log;     // debug names in draw order
    std::vector<std::string> sources;      // generated vertex + fragment sources
    RenderState current_;                  // public so tests can set a "dirty" state

private:
    int version_ = 45;
    uint32_t next_ = 0;
    ProgramHandle program_, saved_program_;
    RenderState saved_;
    bool have_state_ = false;
};

}  // namespace of

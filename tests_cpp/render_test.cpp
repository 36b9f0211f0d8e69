#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <random>

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/render/index_order.h"
#include "openflipper/render/mock_backend.h"
#include "openflipper/render/renderer.h"
#include "openflipper/render/shader_cache.h"
#include "openflipper/render/shader_gen.h"
#include "openflipper/render/sort_key.h"
#include "openflipper/render/view.h"

using namespace of;

namespace {

// A node emitting n render objects cycling through the given shadings.
class ManyNode : public BaseNode {
public:
    ManyNode(int n, std::vector<std::string> shadings) : n_(n), shadings_(std::move(shadings)) {}
    void emit(GeometrySink& sink, const TraversalState& st, DrawMode) const override {
        for (int i = 0; i < n_; ++i) {
            RenderObject ro;
            ro.debug_name = "obj" + std::to_string(i);
            ro.shader.shading = shadings_[size_t(i) % shadings_.size()];
            ro.count = 3;
            ro.state = st.state;
            ro.state.line_width = float(1 + i % 2);
            if (i == 0) ro.layer = Layer::Overlay;
            sink.add(std::move(ro));
        }
    }

private:
    int n_;
    std::vector<std::string> shadings_;
};

class Plain : public Renderer {
public:
    std::string name() const override { return "plain"; }
};

}  // namespace

TEST(ShaderCache, CompilesEachDistinctDescriptionOnce) {
    MockBackend b;
    ShaderCache cache(b);
    GpuCache buffers(b);
    BaseNode root;
    root.add_child<ManyNode>(300, std::vector<std::string>{"blinn_phong", "flat", "unlit"});
    Camera cam;
    Plain r;
    Frame f{b, cache, buffers, root, cam, DrawMode::Smooth, default_lights(), SortMode::Sorted, {}};
    r.render(f);
    r.render(f);
    EXPECT_EQ(cache.compiled(), 3u);
    EXPECT_EQ(b.stats().programs_compiled, 3u);
    EXPECT_EQ(f.stats.draw_calls, 300u);
}

TEST(Renderer, SortingMinimizesSwitchesAndOverlayLast) {
    MockBackend b;
    ShaderCache cache(b);
    GpuCache buffers(b);
    BaseNode root;
    root.add_child<ManyNode>(90, std::vector<std::string>{"blinn_phong", "flat", "unlit"});
    Camera cam;
    Plain r;
    Frame sorted{b, cache, buffers, root, cam, DrawMode::Smooth, default_lights(), SortMode::Sorted, {}};
    r.render(sorted);
    EXPECT_EQ(b.draw_log.back(), "obj0");  // overlay layer drawn last
    Frame unsorted{b, cache, buffers, root, cam, DrawMode::Smooth, default_lights(), SortMode::Unsorted, {}};
    r.render(unsorted);
    EXPECT_LE(sorted.stats.program_switches, 4u);
    EXPECT_GT(unsorted.stats.program_switches, 80u);
}

TEST(Renderer, RestoresState) {
    MockBackend b;
    ShaderCache cache(b);
    GpuCache buffers(b);
    BaseNode root;
    root.add_child<ManyNode>(10, std::vector<std::string>{"unlit"});
    b.current_.blend = true;
    b.current_.line_width = 3;
    StateSnapshot before = b.query_state();
    Camera cam;
    Plain r;
    Frame f{b, cache, buffers, root, cam, DrawMode::Smooth, default_lights(), SortMode::Sorted, {}};
    r.render(f);
    StateSnapshot after = b.query_state();
    EXPECT_TRUE(before == after) << before.diff(after);
}

TEST(SortKey, LayersAndTranslucency) {
    RenderObject a, c;
    a.layer = Layer::Scene;
    c.layer = Layer::Overlay;
    a.program = {5};
    c.program = {1};
    EXPECT_LT(sort_key::make(a, 0.9f), sort_key::make(c, 0.1f));
    RenderObject near_t, far_t;
    near_t.translucent = far_t.translucent = true;
    EXPECT_LT(sort_key::make(far_t, 0.9f), sort_key::make(near_t, 0.1f));  // back to front
    RenderObject opaque;
    EXPECT_LT(sort_key::make(opaque, 0.9f), sort_key::make(near_t, 0.0f));
}

TEST(ShaderGen, ModifiersInjectAtMarkers) {
    register_shader_modifier({"tint", "", "", "", "uniform vec4 u_tint;", "", "frag_color *= u_tint;", ""});
    ShaderDesc d;
    d.modifiers = {"tint"};
    ShaderSources s = generate_shader(d);
    auto at = s.fragment.find("frag_color *= u_tint;");
    ASSERT_NE(at, std::string::npos);
    EXPECT_GT(at, s.fragment.find("//@FRAGMENT_END"));
    EXPECT_NE(s.fragment.find("uniform vec4 u_tint;"), std::string::npos);
    d.modifiers = {"missing"};
    EXPECT_THROW(generate_shader(d), std::invalid_argument);
    d = ShaderDesc{};
    d.shading = "glossy";
    EXPECT_THROW(generate_shader(d), std::invalid_argument);
}

TEST(Renderer, RefusesAGlVersionTheContextCannotRun) {
    MockBackend b;
    Plain needs_43;
    b.set_gl_version(45);
    EXPECT_NO_THROW(check_gl_version(needs_43, b));
    b.set_gl_version(33);
    std::vector<std::string> errors;
    int sink = log().add_sink([&](const LogRecord& r) {
        if (r.level == LogLevel::Error) errors.push_back(r.message);
    });
    try {
        check_gl_version(needs_43, b);
        ADD_FAILURE() << "a 4.3 renderer ran on a 3.3 context";
    } catch (const InvalidInput& e) {
        EXPECT_EQ(std::string(e.what()), "renderer 'plain' needs OpenGL 4.3, the context has 3.3 (mock)");
    }
    log().remove_sink(sink);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("needs OpenGL 4.3"), std::string::npos);
}

TEST(Renderer, TheContextRefusesRenderersItCannotRunAndOffersTheRest) {
    struct Needs46 : Renderer {
        explicit Needs46(std::string n) : n_(std::move(n)) {}
        std::string name() const override { return n_; }
        int required_gl_version() const override { return 46; }
        std::string n_;
    };
    auto offered = [](const std::string& name) {
        auto names = renderer_names();
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    std::vector<std::string> errors;
    int sink = log().add_sink([&](const LogRecord& r) {
        if (r.level == LogLevel::Error) errors.push_back(r.message);
    });
    register_renderer("needs_46", [] { return std::make_unique<Needs46>("needs_46"); });
    EXPECT_TRUE(offered("needs_46"));  // no context yet: nothing to judge by
    set_context_gl(45, "test context");
    EXPECT_FALSE(offered("needs_46"));
    EXPECT_TRUE(offered("basic"));
    const std::string why = "renderer 'needs_46' needs OpenGL 4.6, the context has 4.5 (test context)";
    EXPECT_EQ(refused_renderers().at("needs_46"), why);
    try {
        create_renderer("needs_46");
        ADD_FAILURE() << "a refused renderer was created";
    } catch (const InvalidInput& e) {
        EXPECT_EQ(std::string(e.what()).rfind(why, 0), 0u) << e.what();
    }
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], why + ": not offered");
    register_renderer("needs_46_late", [] { return std::make_unique<Needs46>("needs_46_late"); });  // after the context: judged at once
    EXPECT_FALSE(offered("needs_46_late"));
    EXPECT_EQ(errors.size(), 2u);
    set_context_gl(46, "newer context");  // one that can run them offers them again
    EXPECT_TRUE(offered("needs_46") && offered("needs_46_late"));
    EXPECT_TRUE(refused_renderers().empty());
    log().remove_sink(sink);
    unregister_renderer("needs_46");
    unregister_renderer("needs_46_late");
    set_context_gl(0, "");
}

TEST(Renderer, TheBuiltInBasicRendererIsAlwaysThereAndNeedsNoStorageBuffers) {
    unregister_renderer("basic");  // the core's own stays
    auto names = renderer_names();
    ASSERT_NE(std::find(names.begin(), names.end(), "basic"), names.end());
    auto basic = create_renderer("basic");
    EXPECT_EQ(basic->required_gl_version(), 33);
    // A face-selected mesh's render object draws without the 4.3 storage-buffer path.
    MockBackend b;
    b.set_gl_version(33);
    ShaderCache shaders(b);
    GpuCache buffers(b);
    struct SelectedFaces : BaseNode {
        void emit(GeometrySink& sink, const TraversalState& st, DrawMode) const override {
            RenderObject ro;
            ro.debug_name = "selected";
            ro.count = 3;
            ro.state = st.state;
            ro.shader.face_data = ro.shader.selection = ro.shader.face_colors = true;
            ro.face_selection = {7};
            sink.add(std::move(ro));
        }
    } root;
    Camera cam;
    Frame f{b, shaders, buffers, root, cam};
    basic->render(f);
    EXPECT_EQ(f.stats.draw_calls, 1u);
    ASSERT_FALSE(b.sources.empty());
    for (const std::string& src : b.sources) EXPECT_EQ(src.find("#version 430"), std::string::npos);
}

TEST(View, NamedFrustumOverlaysAreSetMovedAndRemoved) {
    Scene scene;
    View view(scene, 32, 32);
    Camera cam;
    cam.look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
    view.set_frustum("bob:main", cam);
    view.set_frustum("carol:main", cam, {1, 0, 0, 1});
    cam.orbit(30, 0);
    view.set_frustum("bob:main", cam);  // moves bob's, adds nothing
    EXPECT_EQ(view.overlay_names(), (std::vector<std::string>{"bob:main", "carol:main"}));
    view.remove_overlay("bob:main");
    view.remove_overlay("nobody");
    EXPECT_EQ(view.overlay_names(), (std::vector<std::string>{"carol:main"}));
}

TEST(Renderer, OptionsARendererDoesNotTakeAreRefused) {
    Plain r;
    check_renderer_options(r, {});
    try {
        check_renderer_options(r, {{"passes", 4}});
        FAIL() << "expected InvalidInput";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("renderer 'plain' has no option 'passes' (options: none)"), std::string::npos);
    }
}

TEST(Stereo, ModesEyeRectanglesAndAnaglyphMatrices) {
    EXPECT_EQ(parse_stereo_mode("side_by_side"), StereoMode::SideBySide);
    EXPECT_THROW(parse_stereo_mode("interlaced"), InvalidInput);
    auto sbs = stereo_eye_rects(StereoMode::SideBySide, {10, 20, 101, 50});
    EXPECT_EQ(sbs[0].x, 10);
    EXPECT_EQ(sbs[0].width, 50);
    EXPECT_EQ(sbs[1].x, 60);
    EXPECT_EQ(sbs[1].width, 51);
    auto tb = stereo_eye_rects(StereoMode::TopBottom, {0, 0, 40, 31});
    EXPECT_EQ(tb[0].height, 15);
    EXPECT_EQ(tb[1].y, 15);
    EXPECT_EQ(tb[1].height, 16);
    AnaglyphMatrices rc = anaglyph_matrices(StereoMode::Anaglyph);
    EXPECT_EQ(rc.left[0], 1.0f);  // red from the left eye
    EXPECT_EQ(rc.right[4] + rc.right[8], 2.0f);  // green and blue from the right
}

namespace {

// An n x n grid of quads as triangles, in a shuffled order (a bad order for the vertex cache),
// with its last triangle repeated (duplicates must map one to one), and its float positions.
void shuffled_grid(int n, std::vector<uint32_t>& tris, std::vector<float>& pos) {
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) pos.insert(pos.end(), {float(x), float(y), 0.f});
    std::vector<std::array<uint32_t, 3>> t;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const uint32_t a = uint32_t(y * (n + 1) + x), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
            t.push_back({a, b, d});
            t.push_back({a, d, c});
        }
    t.push_back(t.back());
    std::mt19937 rng(7);
    std::shuffle(t.begin(), t.end(), rng);
    for (auto& tri : t) tris.insert(tris.end(), tri.begin(), tri.end());
}

bool same_cycle(const uint32_t* a, const uint32_t* b) {
    for (int r = 0; r < 3; ++r)
        if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
    return false;
}

// Brute force: out's triangle t is in's triangle source[t], and source is a permutation.
void expect_sources(const std::vector<uint32_t>& in, const of::IndexOrder& r) {
    ASSERT_EQ(r.triangles.size(), in.size());
    ASSERT_EQ(r.source.size(), in.size() / 3);
    for (size_t t = 0; t < r.source.size(); ++t) ASSERT_TRUE(same_cycle(&r.triangles[3 * t], &in[3 * size_t(r.source[t])])) << t;
    std::vector<uint32_t> sorted = r.source;
    std::sort(sorted.begin(), sorted.end());
    std::vector<uint32_t> all(sorted.size());
    std::iota(all.begin(), all.end(), 0u);
    EXPECT_EQ(sorted, all);
}

double fifo_acmr(const std::vector<uint32_t>& tris) {
    // Misses of a 32-entry FIFO per triangle, counted here (the reference for the optimizer's own statistics).
    std::vector<uint32_t> fifo;
    size_t misses = 0;
    for (uint32_t v : tris)
        if (std::find(fifo.begin(), fifo.end(), v) == fifo.end()) {
            ++misses;
            fifo.push_back(v);
            if (fifo.size() > 32) fifo.erase(fifo.begin());
        }
    return double(misses) / double(tris.size() / 3);
}

}  // namespace

TEST(IndexOrder, EveryOutputTriangleIsItsSourceAndTheCacheMissesDrop) {
    std::vector<uint32_t> tris;
    std::vector<float> pos;
    shuffled_grid(40, tris, pos);
    const size_t nv = pos.size() / 3;
    const of::IndexOrder cache = of::cache_order(tris, nv), full = of::full_order(tris, pos, nv);
    expect_sources(tris, cache);
    expect_sources(tris, full);
    EXPECT_LT(fifo_acmr(cache.triangles), 0.6 * fifo_acmr(tris));
    EXPECT_NEAR(full.acmr, fifo_acmr(full.triangles), 1e-3);
}

TEST(IndexOrder, TheTwoStepsGiveTheOrderOfTheSynchronousPath) {
    std::vector<uint32_t> tris;
    std::vector<float> pos;
    shuffled_grid(25, tris, pos);
    const size_t nv = pos.size() / 3;
    const of::IndexOrder cache = of::cache_order(tris, nv);
    const of::IndexOrder over = of::overdraw_order(cache.triangles, pos, nv);
    const of::IndexOrder full = of::full_order(tris, pos, nv);
    EXPECT_EQ(over.triangles, full.triangles);
    expect_sources(cache.triangles, over);
}

TEST(IndexOrder, EmptyInputGivesEmptyOrder) {
    const of::IndexOrder r = of::full_order({}, {}, 0);
    EXPECT_TRUE(r.triangles.empty());
    EXPECT_TRUE(r.source.empty());
}

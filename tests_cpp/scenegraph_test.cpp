#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "openflipper/scenegraph/camera.h"
#include "openflipper/core/errors.h"
#include "openflipper/scenegraph/draw_mode.h"
#include "openflipper/scenegraph/navigation.h"
#include "openflipper/scenegraph/off_axis.h"
#include "openflipper/scenegraph/node.h"
#include "openflipper/scenegraph/viewport.h"

using namespace of;

TEST(Camera, ProjectUnprojectTopLeftOrigin) {
    Camera c;
    c.set_viewport(200, 100);
    c.look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    Vec3 p = c.project({0, 0, 0});
    EXPECT_NEAR(p[0], 100, 1e-9);
    EXPECT_NEAR(p[1], 50, 1e-9);
    Vec3 up = c.project({0, 0.5, 0});
    EXPECT_LT(up[1], 50);  // y points down
    Vec3 w = c.unproject({12.5, 80.5, 0.4});
    Vec3 back = c.project(w);
    EXPECT_NEAR(back[0], 12.5, 1e-7);
    EXPECT_NEAR(back[1], 80.5, 1e-7);
    EXPECT_NEAR(back[2], 0.4, 1e-9);
}

TEST(Camera, ViewAllFramesTheBox) {
    Camera c;
    c.set_viewport(64, 64);
    BoundingBox b;
    double lo[3] = {-1, -2, -3}, hi[3] = {3, 2, 1};
    b.extend(lo);
    b.extend(hi);
    c.view_all(b);
    for (int i = 0; i < 8; ++i) {
        Vec3 p = c.project({(i & 1) ? 3.0 : -1.0, (i & 2) ? 2.0 : -2.0, (i & 4) ? 1.0 : -3.0});
        EXPECT_GE(p[0], 0);
        EXPECT_LE(p[0], 64);
        EXPECT_GT(p[2], 0);
        EXPECT_LT(p[2], 1);
    }
    c.orthographic();
    EXPECT_EQ(c.projection_matrix()[15], 1.0);
    EXPECT_THROW(c.perspective(0), std::invalid_argument);
}

TEST(Camera, ATileSeesItsPartOfTheFullImage) {
    // A tile's pixel of a point is the full image's pixel less the tile's corner, at the same depth.
    for (int kind = 0; kind < 3; ++kind) {
        Camera full;
        full.set_viewport(200, 100);
        full.look_at({1, 2, 5}, {0, 0, 0}, {0, 1, 0});
        if (kind == 1) full.orthographic();
        if (kind == 2) full.set_active_eye(Eye::Left);  // an off-axis stereo frustum
        Camera tile = full;
        tile.set_viewport(50, 40);
        tile.set_tile(200, 100, 30, 20);
        EXPECT_TRUE(tile.is_tile());
        for (Vec3 p : {Vec3{0, 0, 0}, Vec3{0.4, -0.3, 0.2}, Vec3{-0.7, 0.5, -0.4}}) {
            Vec3 a = full.project(p), b = tile.project(p);
            EXPECT_NEAR(b[0], a[0] - 30, 1e-9);
            EXPECT_NEAR(b[1], a[1] - 20, 1e-9);
            EXPECT_NEAR(b[2], a[2], 1e-12);
        }
        tile.clear_tile();
        EXPECT_FALSE(tile.is_tile());
    }
    Camera c;
    EXPECT_THROW(c.set_tile(0, 10, 0, 0), InvalidInput);
}

TEST(Camera, TightViewAllFitsTheProjectedBox) {
    BoundingBox box;
    box.valid = true;
    box.min = {-1, -0.2, -0.5};
    box.max = {1, 0.2, 0.5};
    Camera c;
    c.set_viewport(160, 120);
    c.look_at({2, 1, 4}, {0, 0, 0}, {0, 1, 0});
    c.view_all_tight(box, 0.0);
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    for (int k = 0; k < 8; ++k) {
        Vec3 p{(k & 1) ? box.max[0] : box.min[0], (k & 2) ? box.max[1] : box.min[1], (k & 4) ? box.max[2] : box.min[2]};
        Vec3 w = c.project(p);
        for (int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], w[size_t(i)]), hi[i] = std::max(hi[i], w[size_t(i)]);
    }
    // Inside the frame, and touching it on one side (no margin asked for).
    EXPECT_GE(lo[0], -1e-6);
    EXPECT_GE(lo[1], -1e-6);
    EXPECT_LE(hi[0], 160 + 1e-6);
    EXPECT_LE(hi[1], 120 + 1e-6);
    double touch = std::min({lo[0], lo[1], 160 - hi[0], 120 - hi[1]});
    EXPECT_NEAR(touch, 0.0, 1e-6);
}

TEST(Camera, OrbitKeepsDistanceZoomMovesCloser) {
    Camera c;
    c.look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    c.orbit(90, 0);
    EXPECT_NEAR(std::hypot(c.eye()[0], c.eye()[1], c.eye()[2]), 5, 1e-9);
    c.zoom(2);
    EXPECT_NEAR(std::hypot(c.eye()[0], c.eye()[1], c.eye()[2]), 2.5, 1e-9);
}

TEST(Layout, Viewports) {
    auto q = layout_viewports(Layout::Quad, 101, 51);
    ASSERT_EQ(q.size(), 4u);
    EXPECT_EQ(q[3].x, 50);
    EXPECT_EQ(q[3].width, 51);
    EXPECT_EQ(layout_viewports(Layout::Vertical, 10, 10)[1].y, 5);
    EXPECT_THROW(parse_layout("triple"), std::invalid_argument);
}

TEST(DrawMode, ParseAndList) {
    EXPECT_TRUE(has(parse_draw_mode("flat+wireframe"), DrawMode::Wireframe));
    try {
        parse_draw_mode("glossy");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("smooth"), std::string::npos);
    }
}

TEST(DrawMode, TypesRegisterTheirOwnModes) {
    const DrawMode a = register_draw_mode("test_mode_a");
    const DrawMode b = register_draw_mode("test_mode_b");
    EXPECT_EQ(register_draw_mode("test_mode_a"), a);  // the same bit for the same name
    EXPECT_NE(a, b);
    for (const std::string& name : builtin_draw_mode_names()) EXPECT_FALSE(has(parse_draw_mode(name), a | b)) << name;
    EXPECT_EQ(parse_draw_mode("flat+test_mode_b"), DrawMode::Flat | b);
    EXPECT_EQ(draw_mode_to_string(a | DrawMode::Points), "points+test_mode_a");
    const auto names = draw_mode_names();
    EXPECT_EQ(names.size(), builtin_draw_mode_names().size() + 2);
    EXPECT_THROW(register_draw_mode("a+b"), std::invalid_argument);
    EXPECT_THROW(register_draw_mode(""), std::invalid_argument);
}

TEST(Nodes, BoundingBoxesPropagateWithTransforms) {
    BaseNode root;
    auto& t = root.add_child<TransformNode>(Mat4{2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 10, 0, 0, 1});
    BoundingBox b;
    double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    b.extend(lo);
    b.extend(hi);
    t.add_child<BoundingBoxNode>(b);
    BoundingBox r = root.bounding_box();
    EXPECT_TRUE(r.valid);
    EXPECT_DOUBLE_EQ(r.min[0], 10);
    EXPECT_DOUBLE_EQ(r.max[0], 12);
    EXPECT_DOUBLE_EQ(r.max[2], 2);
}

// A state node sets the parts of the render state it has and keeps the rest as its parent left them.
TEST(Nodes, StateNodeSetsOnlyItsPartsForItsSubtree) {
    BaseNode root;
    StateChanges outer;
    outer.point_size = 12.0f;
    outer.cull_back = true;
    auto& a = root.add_child<StateNode>(outer);
    StateChanges inner;
    inner.cull_back = false;
    auto& b = a.add_child<StateNode>(inner);
    auto& leaf = b.add_child<BaseNode>("leaf");
    auto& sibling = root.add_child<BaseNode>("sibling");
    TraversalState start;
    start.state.depth_test = false;
    std::map<const BaseNode*, RenderState> seen;
    root.traverse(start, [&](const BaseNode& n, const TraversalState& st) { seen[&n] = st.state; });
    EXPECT_FLOAT_EQ(seen[&leaf].point_size, 12.0f);  // from the outer node
    EXPECT_FALSE(seen[&leaf].cull_back);              // the inner node's own wins
    EXPECT_FALSE(seen[&leaf].depth_test);             // neither sets it: as inherited
    EXPECT_TRUE(seen[&a].cull_back);
    EXPECT_FLOAT_EQ(seen[&sibling].point_size, RenderState{}.point_size);  // outside the subtree: untouched
}

// A 2 x 1 screen in the z = 0 plane; an eye right in front of its center sees
// a symmetric frustum, an eye off to the side an asymmetric one whose edges
// still pass through the corners.
TEST(OffAxis, FrustumThroughTheCorners) {
    Screen s{{-1, -0.5, 0}, {1, -0.5, 0}, {-1, 0.5, 0}};
    Mat4 p = off_axis_projection(s, {0, 0, 2}, 1.0, 10.0);
    EXPECT_NEAR(p[0], 2.0 * 1 / 1.0, 1e-12);   // 2n / (r - l) with l, r = -0.5, 0.5 at n = 1
    EXPECT_NEAR(p[5], 2.0 * 1 / 0.5, 1e-12);   // 2n / (t - b) with b, t = -0.25, 0.25
    EXPECT_NEAR(p[8], 0.0, 1e-12);             // symmetric
    Vec3 eye{0.7, -0.2, 1.5};
    Mat4 v = off_axis_view(s, eye), q = off_axis_projection(s, eye, 0.1, 10.0);
    for (const Vec3& corner : {s.lower_left, s.lower_right, s.upper_left}) {
        double ec[4];  // eye coordinates of the corner, then clip = q * ec
        for (int r = 0; r < 4; ++r)
            ec[r] = v[size_t(r)] * corner[0] + v[size_t(4 + r)] * corner[1] + v[size_t(8 + r)] * corner[2] + v[size_t(12 + r)];
        double x = q[0] * ec[0] + q[4] * ec[1] + q[8] * ec[2] + q[12] * ec[3];
        double y = q[1] * ec[0] + q[5] * ec[1] + q[9] * ec[2] + q[13] * ec[3];
        double w = q[3] * ec[0] + q[7] * ec[1] + q[11] * ec[2] + q[15] * ec[3];
        EXPECT_NEAR(std::fabs(x / w), 1.0, 1e-12);
        EXPECT_NEAR(std::fabs(y / w), 1.0, 1e-12);
    }
    EXPECT_THROW(off_axis_projection(s, {0, 0, -1}, 0.1, 10.0), InvalidInput);
    EXPECT_THROW(screen_frame(Screen{{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}}), InvalidInput);
}

TEST(OffAxis, CameraKeepsItsImageAtTheNominalEye) {
    Camera c;
    c.set_viewport(200, 100);
    c.look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
    Screen s{{-1, -0.5, 0}, {1, -0.5, 0}, {-1, 0.5, 0}};
    c.perspective(2 * std::atan(0.5 / 2.0) * 180.0 / 3.14159265358979323846);
    Vec3 a = c.project({0.3, -0.2, 0.5});
    c.off_axis(s, {0, 0, 2});
    Vec3 b = c.project({0.3, -0.2, 0.5});
    EXPECT_NEAR(a[0], b[0], 1e-9);
    EXPECT_NEAR(a[1], b[1], 1e-9);
    EXPECT_THROW(c.set_tracked_eye({0, 0, -0.5}), InvalidInput);
}

TEST(Navigation, DragsAndKeysMoveTheCamera) {
    Camera c;
    c.set_viewport(100, 100);
    c.look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
    Navigator nav;
    InputEvent press;
    press.type = InputEvent::Type::MousePress;
    press.button = MouseButton::Right;
    press.x = press.y = 50;
    EXPECT_TRUE(nav.handle(c, press));
    EXPECT_EQ(nav.dragging(), DragKind::Zoom);
    InputEvent move = press;
    move.type = InputEvent::Type::MouseMove;
    move.y = 40;  // up by 10 px: zoom in by e^0.1
    EXPECT_TRUE(nav.handle(c, move));
    EXPECT_NEAR(c.eye()[2], 4 / std::exp(0.1), 1e-12);
    InputEvent key;
    key.type = InputEvent::Type::KeyPress;
    key.key = 0x123;
    EXPECT_FALSE(nav.handle(c, key));
}

namespace {
struct RecordingSink : GeometrySink {
    struct Lines {
        const void* key;
        uint64_t version;
        std::vector<float> xyz;
    };
    std::vector<Lines> lines_seen;
    std::vector<RenderObject> added;
    GpuGeometry geometry(const DataObject&) override { return {}; }
    GpuGeometry lines(const void* key, const std::vector<float>& xyz, uint64_t version) override {
        lines_seen.push_back({key, version, xyz});
        GpuGeometry g;
        g.n_vertices = uint32_t(xyz.size() / 3);
        return g;
    }
    TextureHandle texture(const TextureImage&) override { return {}; }
    void add(RenderObject ro) override { added.push_back(std::move(ro)); }
};
}  // namespace

TEST(Nodes, FrustumHasTwelveEdgesThroughTheCameraCornersAndItsName) {
    Camera cam;
    cam.set_viewport(40, 20);
    cam.look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    cam.set_near_far(1, 10);
    FrustumNode f(cam, {0, 1, 1, 1}, "bob:main");
    RecordingSink sink;
    f.emit(sink, TraversalState{}, DrawMode::Smooth);
    ASSERT_EQ(sink.lines_seen.size(), 1u);
    const auto& xyz = sink.lines_seen[0].xyz;
    ASSERT_EQ(xyz.size(), 12u * 2u * 3u);
    EXPECT_EQ(sink.lines_seen[0].key, &f);  // its own address unless told otherwise
    ASSERT_EQ(sink.added.size(), 1u);
    EXPECT_EQ(sink.added[0].count, 24u);
    EXPECT_EQ(f.name(), "bob:main");
    // Every corner of the view volume is an end of exactly three edges.
    for (int i = 0; i < 8; ++i) {
        Vec3 c = cam.unproject({(i & 1) ? 40.0 : 0.0, (i & 2) ? 20.0 : 0.0, (i & 4) ? 1.0 : 0.0});
        int ends = 0;
        for (size_t p = 0; p < xyz.size(); p += 3)
            if (std::abs(xyz[p] - c[0]) < 1e-4 && std::abs(xyz[p + 1] - c[1]) < 1e-4 && std::abs(xyz[p + 2] - c[2]) < 1e-4) ++ends;
        EXPECT_EQ(ends, 3) << "corner " << i;
    }
    // The far plane's half height is far * tan(fovy / 2).
    Vec3 top = cam.unproject({20.0, 0.0, 1.0});
    EXPECT_NEAR(top[1], 10 * std::tan(22.5 * M_PI / 180.0), 1e-6);
}

TEST(Nodes, LinesMadePerFrameKeepTheirCacheKey) {
    int owner = 0;
    LinesNode a(std::vector<float>{0, 0, 0, 1, 1, 1}, {1, 1, 1, 1});
    a.set_cache_key(&owner, 42);
    RecordingSink sink;
    a.emit(sink, TraversalState{}, DrawMode::Smooth);
    ASSERT_EQ(sink.lines_seen.size(), 1u);
    EXPECT_EQ(sink.lines_seen[0].key, &owner);
    EXPECT_EQ(sink.lines_seen[0].version, 42u);
}

TEST(Camera, StereoEyesShareTheFocalPlaneThroughShiftedFrusta) {
    Camera c;
    c.set_viewport(200, 100);
    c.look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    c.set_near_far(1, 10);
    c.set_eye_separation(0.5);
    c.set_focal_distance(4);
    Camera left = c.for_eye(Eye::Left), right = c.for_eye(Eye::Right);
    Vec3 fl = left.project({0.3, 0.2, 1}), fr = right.project({0.3, 0.2, 1});  // on the focal plane (4 in front of the eye)
    EXPECT_NEAR(fl[0], fr[0], 1e-9);
    EXPECT_NEAR(fl[1], fr[1], 1e-9);
    EXPECT_GT(left.project({0, 0, 3})[0], right.project({0, 0, 3})[0] + 1);  // nearer: crossed parallax
    // glFrustum's (r + l) / (r - l) with the left eye's window moved right by separation / 2 * near / focal.
    double top = std::tan(22.5 * 3.14159265358979323846 / 180), half_width = 2 * top, shift = 0.25 / 4;
    EXPECT_NEAR(left.projection_matrix()[8], 2 * shift / (2 * half_width), 1e-12);
    EXPECT_NEAR(right.projection_matrix()[8], -2 * shift / (2 * half_width), 1e-12);
    EXPECT_NEAR(left.view_matrix()[12], c.view_matrix()[12] + 0.25, 1e-12);  // the scene moves right for the left eye
    c.set_eye_separation(0);
    EXPECT_EQ(c.for_eye(Eye::Left).projection_matrix(), c.projection_matrix());  // zero separation: mono, bit for bit
    EXPECT_EQ(c.for_eye(Eye::Right).view_matrix(), c.view_matrix());
    EXPECT_THROW(c.set_eye_separation(-1), std::invalid_argument);
    EXPECT_THROW(c.set_focal_distance(-2), std::invalid_argument);
    EXPECT_EQ(parse_eye("left"), Eye::Left);
    EXPECT_THROW(parse_eye("middle"), std::invalid_argument);
}

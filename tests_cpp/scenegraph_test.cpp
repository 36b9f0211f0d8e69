#include <gtest/gtest.h>

#include <cmath>

#include "openflipper/scenegraph/camera.h"
#include "openflipper/scenegraph/draw_mode.h"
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

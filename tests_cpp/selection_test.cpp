// Selection module: lasso kernels, camera math, the Embree BVH and the mesh
// selector against brute-force references on real meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <set>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/plugin_manager.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/lasso.h"
#include "openflipper/selection/mesh_bvh.h"
#include "openflipper/selection/selector.h"
#include "openflipper/selection/selectors.h"
#include "openflipper/selection/visibility.h"
#include "openflipper/types/mesh_object.h"

namespace fs = std::filesystem;
using namespace of;
using namespace of::sel;

namespace {

const fs::path kData = OF_DATA_DIR;

class Selection : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // The type plug-ins put the mesh and point-cloud selectors in their types' hooks.
        for (const char* p : {"type_mesh", "type_pointcloud", "file_off", "file_obj"})
            if (!PluginManager::instance().is_loaded(p))
                PluginManager::instance().load_library(std::string(OF_PLUGIN_BUILD_DIR) + "/of_plugin_" + p + ".so");
    }
    TriangleMeshObject& load(const char* name) {
        FileOptions o;
        o.force_triangles = true;
        ObjectId id = scene_.load((kData / "meshes" / name).string(), o);
        auto* m = as_triangle_mesh(&scene_.object(id));
        EXPECT_NE(m, nullptr);
        return *m;
    }
    Scene scene_;
};

// A camera looking at the mesh from +z (perspective, OpenGL conventions).
ViewParams camera_for(const TriangleMeshObject& m, int w = 200, int h = 150) {
    auto bb = m.bounding_box();
    double c[3], d = 0;
    for (int i = 0; i < 3; ++i) c[i] = 0.5 * (bb.min[size_t(i)] + bb.max[size_t(i)]), d += std::pow(bb.max[size_t(i)] - bb.min[size_t(i)], 2);
    d = std::sqrt(d);
    ViewParams v;
    v.width = w, v.height = h;
    v.view = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -c[0], -c[1], -c[2] - 1.5 * d, 1};
    double n = 0.05 * d, f = 5 * d, t = 1.0 / std::tan(0.4), a = double(w) / h;
    v.projection = {t / a, 0, 0, 0, 0, t, 0, 0, 0, 0, (f + n) / (n - f), -1, 0, 0, 2 * f * n / (n - f), 0};
    return v;
}

bool brute_inside(const std::vector<double>& poly, double x, double y) {
    bool in = false;
    size_t n = poly.size() / 2;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        double ax = poly[2 * i], ay = poly[2 * i + 1], bx = poly[2 * j], by = poly[2 * j + 1];
        if ((ay > y) != (by > y) && x < (bx - ax) * (y - ay) / (by - ay) + ax) in = !in;
    }
    return in;
}

double ray_tri(const Vec3& o, const Vec3& d, const OpenMesh::Vec3d& a, const OpenMesh::Vec3d& b, const OpenMesh::Vec3d& c) {
    OpenMesh::Vec3d O(o[0], o[1], o[2]), D(d[0], d[1], d[2]);
    auto e1 = b - a, e2 = c - a, p = OpenMesh::cross(D, e2);
    double det = OpenMesh::dot(e1, p);
    if (std::fabs(det) < 1e-300) return INFINITY;
    double inv = 1 / det;
    auto s = O - a;
    double u = OpenMesh::dot(s, p) * inv;
    auto q = OpenMesh::cross(s, e1);
    double v = OpenMesh::dot(D, q) * inv, t = OpenMesh::dot(e2, q) * inv;
    return (u >= 0 && v >= 0 && u + v <= 1) ? t : INFINITY;
}

}  // namespace

TEST(SelectionKernels, PolygonTesterMatchesBruteForceOnSelfIntersectingPolygon) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(0, 100);
    std::vector<double> poly;
    for (int i = 0; i < 40; ++i) poly.push_back(U(rng)), poly.push_back(U(rng));  // random, self-intersecting
    check_polygon(poly.data(), poly.size() / 2);
    PolygonTester t(poly.data(), poly.size() / 2);
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
        double x = U(rng) * 1.1 - 5, y = U(rng) * 1.1 - 5;
        ASSERT_EQ(t.inside(x, y), brute_inside(poly, x, y)) << x << "," << y;
        inside += t.inside(x, y);
    }
    EXPECT_GT(inside, 1000);
}

// The tester's grid (lookups for cells away from edges) against its exact
// band test and brute force: polygons from 3 to 2000 points, from a few
// pixels to 1e6 pixels wide, queried on the grid's cell boundaries, near
// the vertices and at random.
TEST(SelectionKernels, PolygonTesterGridMatchesExactTest) {
    std::mt19937 rng(11);
    for (double size : {3.0, 100.0, 900.0, 1e6}) {
        for (int n : {3, 7, 64, 600}) {
            SCOPED_TRACE(std::to_string(size) + " " + std::to_string(n));
            std::uniform_real_distribution<double> U(0, size);
            std::vector<double> poly;
            if (n == 64) {  // a star (the bench's lasso shape), mostly simple
                for (int i = 0; i < n; ++i) {
                    const double a = 2 * M_PI * i / n, r = size * (0.35 + 0.14 * std::sin(5 * a));
                    poly.push_back(size / 2 + r * std::cos(a)), poly.push_back(size / 2 + r * std::sin(a));
                }
            } else {
                for (int i = 0; i < n; ++i) poly.push_back(U(rng)), poly.push_back(U(rng));
            }
            check_polygon(poly.data(), poly.size() / 2);
            PolygonTester t(poly.data(), poly.size() / 2);
            std::vector<std::pair<double, double>> q;
            const double step = std::max(size / 512.0, 1.0);  // the grid's cell size
            for (int i = 0; i < 4000; ++i) q.emplace_back(U(rng) * 1.2 - 0.1 * size, U(rng) * 1.2 - 0.1 * size);
            for (int i = 0; i < 2000; ++i) {  // on cell boundaries
                const double cx = std::floor(U(rng) / step) * step, cy = std::floor(U(rng) / step) * step;
                q.emplace_back(cx, U(rng)), q.emplace_back(U(rng), cy);
            }
            for (int i = 0; i < n; ++i)  // next to the vertices
                for (double d : {1e-9, 1e-3, 0.5})
                    q.emplace_back(poly[2 * size_t(i)] + d * step, poly[2 * size_t(i) + 1] - d * step);
            int inside = 0, mismatches = 0;
            for (auto [x, y] : q) {
                const bool in = t.inside(x, y);
                ASSERT_EQ(in, t.inside_exact(x, y)) << x << "," << y;
                mismatches += in != brute_inside(poly, x, y);  // the formulas round differently on an edge
                inside += in;
            }
            EXPECT_LE(mismatches, 2);
            EXPECT_GT(inside, 20);  // not trivially outside
        }
    }
}

TEST(SelectionKernels, BadPolygonsThrow) {
    std::vector<double> two{0, 0, 1, 1};
    EXPECT_THROW(check_polygon(two.data(), 2), InvalidInput);
    std::vector<double> line{0, 0, 1, 1, 2, 2, 3, 3};
    EXPECT_THROW(check_polygon(line.data(), 4), InvalidInput);
    std::vector<double> same{1, 1, 1, 1, 1, 1};
    EXPECT_THROW(check_polygon(same.data(), 3), InvalidInput);
    std::vector<double> nan{0, 0, 1, 0, std::nan(""), 1};
    EXPECT_THROW(check_polygon(nan.data(), 3), InvalidInput);
    std::vector<double> ok{0, 0, 1, 0, 0, 1};
    EXPECT_NO_THROW(check_polygon(ok.data(), 3));
}

TEST(SelectionKernels, InvertAndEmptyView) {
    Mat4 m{2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1}, inv;
    ASSERT_TRUE(invert(m, inv));
    Mat4 id = mul(m, inv);
    for (int i = 0; i < 16; ++i) EXPECT_NEAR(id[size_t(i)], (i % 5 == 0) ? 1.0 : 0.0, 1e-12);
    ViewParams v;
    EXPECT_THROW(check_view(v), InvalidInput);
}

TEST_F(Selection, VolumeLassoMatchesProjectionAndBruteForce) {
    auto& m = load("bunny.off");
    ViewParams v = camera_for(m);
    std::vector<double> poly{30, 20, 170, 30, 60, 140, 100, 5, 150, 130};  // pentagram-like
    size_t n = m.mesh().n_vertices();
    std::vector<uint8_t> out(n);
    Mat4 mvp = mul(v.projection, v.view);
    size_t count = volume_lasso(out.data(), m.mesh().points()[0].data(), n, 3, mvp, v.width, v.height, poly.data(), 5);
    std::vector<double> xy(2 * n), w(n);
    project_points(xy.data(), w.data(), m.mesh().points()[0].data(), n, 3, mvp, v.width, v.height);
    size_t ref = 0;
    for (size_t i = 0; i < n; ++i) {
        bool in = w[i] > 0 && brute_inside(poly, xy[2 * i], xy[2 * i + 1]);
        EXPECT_EQ(bool(out[i]), in);
        ref += in;
    }
    EXPECT_EQ(count, ref);
    EXPECT_GT(count, 100u);
}

// The depth-buffer visibility (Auto) against exact rays for every candidate,
// for vertices and for face centroids (points that are not mesh vertices).
TEST_F(Selection, SurfaceVisibilityDepthBufferAgreesWithRays) {
    for (const char* name : {"armadillo.obj", "elephant-with-holes.off", "truck.obj"}) {
        SCOPED_TRACE(name);
        auto& m = load(name);
        const auto& mesh = m.mesh();
        ViewParams v = camera_for(m, 640, 480);
        Mat4 mvp = mul(v.projection, v.view);
        auto bvh = mesh_bvh(m);
        const VisibilityMesh vm{mesh.points()[0].data(), mesh.n_vertices(), bvh->triangles.data(), bvh->tri_face.size(),
                                bvh->bvh.get()};
        const double eps = kVisibilityEpsilon * bvh->diagonal;
        std::vector<double> poly{40, 30, 600, 60, 560, 450, 320, 200, 80, 430};
        std::vector<double> centroids;
        for (auto f : mesh.faces()) {
            OpenMesh::Vec3d c(0, 0, 0);
            for (auto u : mesh.fv_range(f)) c += mesh.point(u) / 3.0;
            centroids.insert(centroids.end(), {c[0], c[1], c[2]});
        }
        for (const std::vector<double>* pts : {static_cast<const std::vector<double>*>(nullptr), static_cast<const std::vector<double>*>(&centroids)}) {
            const double* p = pts ? pts->data() : mesh.points()[0].data();
            const size_t n = pts ? mesh.n_faces() : mesh.n_vertices();
            std::vector<uint8_t> cand(n);
            const size_t n_cand = volume_lasso(cand.data(), p, n, 3, mvp, v.width, v.height, poly.data(), poly.size() / 2);
            std::vector<uint8_t> fast = cand, exact = cand;
            size_t fast_rays = 0, exact_rays = 0;
            const size_t n_fast = filter_visible(fast.data(), p, n, 3, mvp, v.width, v.height, vm, eps,
                                                 VisibilityMethod::Auto, &fast_rays);
            const size_t n_exact = filter_visible(exact.data(), p, n, 3, mvp, v.width, v.height, vm, eps,
                                                  VisibilityMethod::Rays, &exact_rays);
            size_t differ = 0, outside = 0;
            for (size_t i = 0; i < n; ++i) differ += fast[i] != exact[i], outside += fast[i] && !cand[i];
            EXPECT_EQ(outside, 0u);
            EXPECT_GT(n_cand, 1000u);
            EXPECT_GT(n_exact, n_cand / 10);
            EXPECT_LT(n_exact, n_cand);
            EXPECT_LE(differ, n_cand / 200) << n_fast << " vs " << n_exact;  // <= 0.5%
            EXPECT_LT(fast_rays, n_cand / 2);  // the buffer decided most
            EXPECT_LE(exact_rays, n_cand);
            // The one-call surface lasso (candidates, projection and buffer in one
            // pass for vertices) chooses the same points as the two steps.
            std::vector<uint8_t> fused(n, 7);
            const size_t n_fused = surface_lasso(fused.data(), p, n, 3, mvp, v.width, v.height, poly.data(),
                                                 poly.size() / 2, vm, eps);
            size_t fused_differ = 0;
            for (size_t i = 0; i < n; ++i) fused_differ += fused[i] != fast[i];
            EXPECT_LE(fused_differ, pts ? 0u : 2u) << n_fused << " vs " << n_fast;
        }
    }
}

// A mesh reaching behind the eye has no depth buffer: every candidate gets a ray.
TEST_F(Selection, SurfaceVisibilityBehindTheEyeUsesRays) {
    auto& m = load("armadillo.obj");
    const auto& mesh = m.mesh();
    ViewParams v = camera_for(m, 640, 480);
    auto bb = m.bounding_box();
    v.view[14] += 1.35 * std::sqrt(std::pow(bb.max[0] - bb.min[0], 2) + std::pow(bb.max[1] - bb.min[1], 2) +
                                  std::pow(bb.max[2] - bb.min[2], 2));  // the eye inside the mesh's box
    Mat4 mvp = mul(v.projection, v.view);
    auto bvh = mesh_bvh(m);
    const VisibilityMesh vm{mesh.points()[0].data(), mesh.n_vertices(), bvh->triangles.data(), bvh->tri_face.size(),
                            bvh->bvh.get()};
    std::vector<double> poly{0, 0, 640, 0, 640, 480, 0, 480};
    std::vector<uint8_t> cand(mesh.n_vertices());
    const size_t n_cand = volume_lasso(cand.data(), mesh.points()[0].data(), cand.size(), 3, mvp, v.width, v.height,
                                       poly.data(), 4);
    ASSERT_GT(n_cand, std::max<size_t>(1024, bvh->tri_face.size() / 32));  // enough for the depth buffer
    size_t behind = 0;
    for (auto u : mesh.vertices()) {
        const auto& p = mesh.point(u);
        behind += mvp[3] * p[0] + mvp[7] * p[1] + mvp[11] * p[2] + mvp[15] <= 0;
    }
    ASSERT_GT(behind, 0u);
    std::vector<uint8_t> fast = cand, exact = cand;
    size_t rays = 0;
    filter_visible(fast.data(), mesh.points()[0].data(), cand.size(), 3, mvp, v.width, v.height, vm,
                   kVisibilityEpsilon * bvh->diagonal, VisibilityMethod::Auto, &rays);
    filter_visible(exact.data(), mesh.points()[0].data(), cand.size(), 3, mvp, v.width, v.height, vm,
                   kVisibilityEpsilon * bvh->diagonal, VisibilityMethod::Rays);
    EXPECT_EQ(fast, exact);
    EXPECT_EQ(rays, n_cand);
    std::vector<uint8_t> fused(cand.size(), 7);
    rays = 0;
    surface_lasso(fused.data(), mesh.points()[0].data(), cand.size(), 3, mvp, v.width, v.height, poly.data(), 4, vm,
                  kVisibilityEpsilon * bvh->diagonal, VisibilityMethod::Auto, &rays);
    EXPECT_EQ(fused, exact);
    EXPECT_EQ(rays, n_cand);
}

TEST_F(Selection, BvhPickMatchesBruteForceRayTriangle) {
    auto& m = load("bunny.off");
    ViewParams v = camera_for(m);
    const auto& mesh = m.mesh();
    int hits = 0;
    for (double x = 50.5; x < 150; x += 7)
        for (double y = 40.5; y < 110; y += 7) {
            Ray r = window_ray(v, x, y);
            double best = INFINITY;
            int bf = -1;
            for (auto f : mesh.faces()) {
                auto it = mesh.cfv_begin(f);
                auto a = mesh.point(*it++), b = mesh.point(*it++), c = mesh.point(*it);
                double t = ray_tri(r.origin, r.direction, a, b, c);
                if (t >= 0 && t <= 1 && t < best) best = t, bf = f.idx();
            }
            auto hit = pick_object(m, v, x, y);
            ASSERT_EQ(hit.has_value(), bf >= 0);
            if (!hit) continue;
            ++hits;
            EXPECT_NEAR(hit->t, best, 1e-5);
            if (hit->face != bf) {
                EXPECT_LT(std::fabs(hit->t - best), 1e-6);
            }
        }
    EXPECT_GT(hits, 10);
}

TEST_F(Selection, BvhCacheRebuildsOnGeometryUpdate) {
    auto& m = load("bunny.off");
    auto a = mesh_bvh(m);
    EXPECT_EQ(a, mesh_bvh(m));
    scene_.updated(m.id(), UpdateType::Geometry);
    EXPECT_NE(a, mesh_bvh(m));
}

TEST_F(Selection, ApplySelectionChecksAllIndicesFirst) {
    auto& m = load("bunny.off");
    std::vector<int64_t> good{1, 2, 3}, bad{4, int64_t(m.mesh().n_vertices())};
    apply_selection(m, "vertex", good, Mode::Select);
    EXPECT_THROW(apply_selection(m, "vertex", bad, Mode::Select), IndexOutOfRange);
    EXPECT_EQ(m.vertex_selection_data()[4], 0);
    apply_selection(m, "vertex", std::vector<int64_t>{2, 5}, Mode::Toggle);
    std::vector<int> sel;
    for (size_t i = 0; i < m.mesh().n_vertices(); ++i)
        if (m.vertex_selection_data()[i]) sel.push_back(int(i));
    EXPECT_EQ(sel, (std::vector<int>{1, 3, 5}));
    EXPECT_THROW(apply_selection(m, "point", good, Mode::Select), InvalidInput);
}

TEST_F(Selection, ComponentAndBoundaryOnElephant) {
    auto& m = load("elephant-with-holes.off");
    ViewParams v = camera_for(m);
    SelectionRequest r;
    r.view = &v;
    r.point = std::array<double, 2>{100.25, 75.25};
    r.primitive = "face";
    r.metaphor = "component";
    auto comp = compute_selection(m, r);
    EXPECT_FALSE(comp.empty());
    r.metaphor = "boundary";
    r.primitive = "halfedge";
    auto loop = compute_selection(m, r);
    ASSERT_FALSE(loop.empty());
    const auto& mesh = m.mesh();
    std::set<int64_t> in(loop.begin(), loop.end());
    for (int64_t h : loop) {  // a closed loop of boundary halfedges
        OpenMesh::HalfedgeHandle hh{int(h)};
        EXPECT_TRUE(mesh.is_boundary(hh));
        EXPECT_TRUE(in.count(mesh.next_halfedge_handle(hh).idx()));
    }
}

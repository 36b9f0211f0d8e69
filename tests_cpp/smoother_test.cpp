// Smoother plug-in: its parallel C0/C1 kernel (method "parallel") against
// OpenMesh's JacobiLaplaceSmootherT (method "openmesh"), bit for bit, with
// feature tags (not settable from Python; tests_py/test_smoother_parallel.py
// covers the rest of the parameter matrix).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>

#include "openflipper/core/function_registry.h"
#include "openflipper/core/plugin_manager.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/mesh_object.h"

namespace fs = std::filesystem;
using namespace of;

namespace {

const fs::path kData = OF_DATA_DIR;

class Smoother : public ::testing::TestWithParam<std::tuple<const char*, const char*, const char*>> {
protected:
    static void SetUpTestSuite() {
        for (const char* p : {"file_off", "file_ply", "smoother"})
            if (!PluginManager::instance().is_loaded(p))
                PluginManager::instance().load_library(std::string(OF_PLUGIN_BUILD_DIR) + "/of_plugin_" + p + ".so");
    }
    // The mesh, with about 5% of its vertices and 5% of its edges tagged as features (same seed each time).
    TriangleMeshObject& load_with_features(const char* name) {
        FileOptions o;
        o.force_triangles = true;
        auto* m = as_triangle_mesh(&scene_.object(scene_.load((kData / "meshes" / name).string(), o)));
        EXPECT_NE(m, nullptr);
        std::mt19937 rng(5);
        std::bernoulli_distribution tag(0.05);
        for (auto v : m->mesh().vertices()) m->mesh().property(m->vertex_feature(), v) = tag(rng);
        for (auto e : m->mesh().edges()) m->mesh().property(m->edge_feature(), e) = tag(rng);
        return *m;
    }
    std::vector<TriMesh::Point> smooth(const char* method, Args kw) {
        auto [name, component, continuity] = GetParam();
        auto& m = load_with_features(name);
        kw["obj"] = ObjectRef{m.id()};
        kw["iterations"] = int64_t(3);
        kw["component"] = std::string(component);
        kw["continuity"] = std::string(continuity);
        kw["preserve_features"] = true;
        kw["method"] = std::string(method);
        FunctionRegistry::instance().call(scene_, "smoother", "smooth", {}, kw);
        const auto* p = m.mesh().points();
        return {p, p + m.mesh().n_vertices()};
    }
    Scene scene_;
};

void expect_bits_equal(const std::vector<TriMesh::Point>& a, const std::vector<TriMesh::Point>& b) {
    ASSERT_EQ(a.size(), b.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += std::memcmp(&a[i], &b[i], sizeof(a[i])) != 0;
    EXPECT_EQ(differ, 0u) << "of " << a.size() << " vertices";
}

TEST_P(Smoother, PreserveFeaturesMatchesOpenMesh) {
    const auto ours = smooth("parallel", {}), om = smooth("openmesh", {});
    expect_bits_equal(ours, om);
    // Feature vertices and both ends of feature edges stayed; something else moved.
    auto& ref = load_with_features(std::get<0>(GetParam()));
    const TriMesh& mesh = ref.mesh();
    size_t moved = 0;
    for (auto v : mesh.vertices()) {
        bool fixed = mesh.property(ref.vertex_feature(), v) != 0;
        for (auto e : mesh.ve_range(v)) fixed = fixed || mesh.property(ref.edge_feature(), e) != 0;
        const bool same = ours[size_t(v.idx())] == mesh.point(v);
        if (fixed) {
            EXPECT_TRUE(same) << "feature vertex " << v.idx() << " moved";
        }
        moved += !same;
    }
    EXPECT_GT(moved, mesh.n_vertices() / 20);
}

TEST_P(Smoother, PreserveFeaturesWithMaxDistanceMatchesOpenMesh) {
    Args kw{{"max_distance", 1e-4}};
    expect_bits_equal(smooth("parallel", kw), smooth("openmesh", kw));
}

// elephant-with-holes: boundaries, one parallel chunk; horse: 48k vertices, several chunks
// (igea, 134k, took 3 min under ASan in CI).
INSTANTIATE_TEST_SUITE_P(Meshes, Smoother,
                         ::testing::Combine(::testing::Values("elephant-with-holes.off", "horse.ply"),
                                            ::testing::Values("tangential", "normal", "tangential_normal"),
                                            ::testing::Values("C0", "C1")));

}  // namespace

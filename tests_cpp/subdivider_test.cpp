// Subdivider plug-in: a subdivision left by an exception (an allocation
// failure, a cancel) fails the call and leaves the mesh as it was; the
// scheme is detached on the way out (OpenMesh's base destructor would call
// the then pure virtual cleanup and abort the process).
#include <gtest/gtest.h>

#include <filesystem>
#include <new>
#include <utility>

#include "openflipper/core/errors.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/plugin_manager.h"
#include "openflipper/core/progress.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/mesh_object.h"

namespace fs = std::filesystem;
using namespace of;

namespace {

const fs::path kData = OF_DATA_DIR;

// Fails at the report of step `fail_at`, as an allocation there would.
class FailingProgress : public Progress {
public:
    explicit FailingProgress(int fail_at) : fail_at_(fail_at) {}
    void report(double, const std::string&) override {
        if (++reports_ == fail_at_) throw std::bad_alloc();
    }
    bool cancel_requested() const override { return false; }

private:
    int fail_at_, reports_ = 0;
};

// (vertices, faces) of a mesh object.
std::pair<size_t, size_t> counts(const DataObject& obj) {
    if (const auto* t = as_triangle_mesh(&obj)) return {t->mesh().n_vertices(), t->mesh().n_faces()};
    const auto* p = as_poly_mesh(&obj);
    return {p->mesh().n_vertices(), p->mesh().n_faces()};
}

class Subdivider : public ::testing::TestWithParam<const char*> {
protected:
    static void SetUpTestSuite() {
        for (const char* p : {"file_off", "file_obj", "subdivider"})
            if (!PluginManager::instance().is_loaded(p))
                PluginManager::instance().load_library(std::string(OF_PLUGIN_BUILD_DIR) + "/of_plugin_" + p + ".so");
    }
    Scene scene_;
};

TEST_P(Subdivider, AllocationFailureMidwayFailsTheCallAndKeepsTheMesh) {
    const std::string algorithm = GetParam();
    const bool poly = algorithm == "catmull_clark";
    const ObjectId id = scene_.load((kData / "meshes" / (poly ? "horse_quad.obj" : "3holes.off")).string());
    const DataObject& obj = scene_.object(id);
    const auto before = counts(obj);
    Args kw{{"obj", ObjectRef{id}}, {"algorithm", algorithm}, {"steps", int64_t(3)}};
    FailingProgress fail_at_step_2(2);
    EXPECT_THROW(FunctionRegistry::instance().call(scene_, "subdivider", "subdivide", {}, kw, &fail_at_step_2),
                 std::bad_alloc);
    EXPECT_EQ(counts(obj), before);
    EXPECT_EQ(scene_.backups().undo_count(id), 0u);
    // And the same call without the failure still works.
    NullProgress fine;
    kw["steps"] = int64_t(1);
    FunctionRegistry::instance().call(scene_, "subdivider", "subdivide", {}, kw, &fine);
    EXPECT_GT(counts(obj).second, before.second);
}

INSTANTIATE_TEST_SUITE_P(Schemes, Subdivider,
                         ::testing::Values("loop", "sqrt3", "interpolating_sqrt3", "modified_butterfly", "midpoint",
                                           "longest_edge", "catmull_clark"));

}  // namespace

// Inputs that crashed a reader (found by the fuzz/ targets or by a
// sanitizer run), one tiny file each in tests_cpp/fuzz_regressions/, loaded
// through the registry as Scene::load does. Each file has a row below with
// the outcome now expected: the error it must raise, or a clean load.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/plugin_manager.h"

namespace fs = std::filesystem;
using namespace of;

namespace {

const fs::path kDir = fs::path(__FILE__).parent_path() / "fuzz_regressions";

// file -> a piece of the FileFormatError message ("" = loads without error).
const std::map<std::string, std::string> kExpected = {
    // A face index written as a real far outside int64: the cast was UB.
    {"ply_ascii_index_4e24.ply", "expected an integer"},
};

class FuzzRegressions : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        for (const char* p : {"file_obj", "file_off", "file_ply", "file_stl", "file_om", "file_xyz"})
            if (!PluginManager::instance().is_loaded(p))
                PluginManager::instance().load_library(std::string(OF_PLUGIN_BUILD_DIR) + "/of_plugin_" + p + ".so");
    }
};

TEST_F(FuzzRegressions, EveryFileHasAnExpectation) {
    size_t n = 0;
    for (const auto& entry : fs::directory_iterator(kDir)) {
        ++n;
        EXPECT_TRUE(kExpected.count(entry.path().filename().string())) << entry.path() << " has no row in kExpected";
    }
    EXPECT_EQ(n, kExpected.size());
}

TEST_F(FuzzRegressions, EachFileGivesItsExpectedOutcome) {
    for (const auto& [file, error] : kExpected) {
        SCOPED_TRACE(file);
        const std::string path = (kDir / file).string();
        if (error.empty()) {
            EXPECT_NO_THROW(FileFormatRegistry::instance().read(path));
            continue;
        }
        try {
            FileFormatRegistry::instance().read(path);
            ADD_FAILURE() << "loaded, expected an error containing '" << error << "'";
        } catch (const FileFormatError& e) {
            EXPECT_NE(std::string(e.what()).find(error), std::string::npos) << e.what();
        }
    }
}

}  // namespace

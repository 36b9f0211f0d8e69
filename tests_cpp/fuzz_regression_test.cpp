// Inputs that crashed a reader (found by the fuzz/ targets or by a
// sanitizer run), one tiny file each in tests_cpp/fuzz_regressions/, loaded
// through the registry as Scene::load does. Each file has a row below with
// the outcome now expected: the error it must raise, or a clean load.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/plugin_manager.h"
#include "openflipper/types/mesh_object.h"

namespace fs = std::filesystem;
using namespace of;

namespace {

const fs::path kDir = fs::path(__FILE__).parent_path() / "fuzz_regressions";

// file -> a piece of the FileFormatError message ("" = loads without error).
const std::map<std::string, std::string> kExpected = {
    // A face index written as a real far outside int64: the cast was UB.
    {"ply_ascii_index_4e24.ply", "expected an integer"},
    // PLY: "element vertex 0" with x, y, z: the targets were offsets from null data.
    {"ply_zero_vertices_with_faces.ply", "line 15: expected an integer in face 0 of 6"},
    // PLY: a second "face" element (with colors) after a first one: the face colors were read past their array.
    {"ply_second_face_element_with_colors.ply", "line 14: element 'face' declared twice"},
    // OFF: an ST vertex with 9 trailing values; the texture coordinates were read past the 8 kept.
    {"off_st_texcoords_after_9_values.off", ""},
    // OM: a next-halfedge index past the halfedges (OpenMesh wrote outside its array).
    {"om_next_halfedge_out_of_range.om", "damaged connectivity"},
    // OM: a second position chunk with 1 component (OpenMesh's reader asserts).
    // OM: a custom property chunk of an unregistered type (OpenMesh threw std::logic_error).
    {"om_custom_property_unknown_type.om", "byte 7218: OM chunk (entity 0, type 7): a name on a standard chunk"},
    {"om_position_chunk_1d.om", "byte 210: OM chunk (entity 0, type 0): 1 component(s), expected 3"},
    // MSH 4.1: a bounding-entity count of -1 in $Entities (its cast to size_t was UB).
    {"msh_entities_negative_count.msh", "$Entities: a bounding-entity count -1"},
    // MSH: a $NodeData string-tag count of 999843597412 at the end of the file (a 1e12-step loop).
    {"msh_string_tag_count_huge.msh", "the file ends inside the 999843597412 string tags"},
    // MSH: a $NodeData row tagged 6e101 (its cast to int64 was UB).
    {"msh_node_data_tag_6e101.msh", "row 3's tag"},
    // B-spline JSON: a number beyond a double's range (nlohmann's out_of_range escaped the reader).
    {"bspline_json_number_overflow.json", "invalid JSON"},
};

class FuzzRegressions : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        for (const char* p : {"file_obj", "file_off", "file_ply", "file_stl", "file_om", "file_xyz", "file_gmsh", "file_bspline_json"})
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

// The OM reader hands OpenMesh only the chunks it uses; a file written by
// OpenMesh with persistent custom properties (skipped, not refused) still
// loads with its geometry. Guards the chunk sizes the filter computes.
TEST_F(FuzzRegressions, OmCustomPropertiesAreSkipped) {
    OpenMesh::PolyMesh_ArrayKernelT<> m;
    std::vector<OpenMesh::VertexHandle> v;
    for (int i = 0; i < 5; ++i) v.push_back(m.add_vertex({float(i % 2), float(i / 2), float(i) * 0.25f}));
    m.add_face({v[0], v[1], v[3], v[2]});
    m.add_face({v[2], v[3], v[4]});
    OpenMesh::VPropHandleT<int> vi;
    OpenMesh::FPropHandleT<double> fd;
    OpenMesh::MPropHandleT<float> mf;
    m.add_property(vi, "quality");
    m.add_property(fd, "area");
    m.add_property(mf, "scale");
    for (auto vh : m.vertices()) m.property(vi, vh) = vh.idx() * 7;
    for (auto fh : m.faces()) m.property(fd, fh) = 0.5 * fh.idx();
    m.property(mf) = 2.0f;
    for (auto* p : {static_cast<OpenMesh::BaseProperty*>(&m.property(vi)), static_cast<OpenMesh::BaseProperty*>(&m.property(fd)),
                    static_cast<OpenMesh::BaseProperty*>(&m.mproperty(mf))})
        p->set_persistent(true);
    const fs::path path = fs::temp_directory_path() / ("of_om_custom_" + std::to_string(::getpid()) + ".om");
    ASSERT_TRUE(OpenMesh::IO::write_mesh(m, path.string(), OpenMesh::IO::Options::Binary));
    const auto obj = FileFormatRegistry::instance().read(path.string());
    fs::remove(path);
    const auto* poly = as_poly_mesh(obj.get());
    ASSERT_NE(poly, nullptr);
    EXPECT_EQ(poly->mesh().n_vertices(), 5u);
    EXPECT_EQ(poly->mesh().n_faces(), 2u);
    EXPECT_DOUBLE_EQ(poly->mesh().point(OpenMesh::VertexHandle(4))[2], 1.0);
}

}  // namespace

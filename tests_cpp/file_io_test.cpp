// File plug-ins (OBJ, OFF, PLY, STL, OM, XYZ, PTS) through the registry,
// as Scene::load/save use them: real meshes and point clouds with known
// counts, round trips, the malformed suite and truncated files.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/plugin_manager.h"
#include "openflipper/plugins/file_common/mesh_result.h"
#include "openflipper/types/mesh_build.h"
#include "openflipper/types/mesh_object.h"
#include "openflipper/types/point_cloud.h"
#include "openflipper/memory/recycled_blocks.h"

namespace fs = std::filesystem;
using namespace of;

namespace {

const fs::path kData = OF_DATA_DIR;

std::unique_ptr<DataObject> load(const fs::path& p, const FileOptions& o = {});

class FileIO : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        for (const char* p : {"file_obj", "file_off", "file_ply", "file_stl", "file_om", "file_xyz"})
            if (!PluginManager::instance().is_loaded(p))
                PluginManager::instance().load_library(std::string(OF_PLUGIN_BUILD_DIR) + "/of_plugin_" + p + ".so");
    }
    void SetUp() override {
        tmp_ = fs::temp_directory_path() / ("of_file_io_test_" + std::to_string(::getpid()));
        fs::create_directories(tmp_);
    }
    void TearDown() override { fs::remove_all(tmp_); }
    // bytes written to tmp_/name and loaded: the FileFormatError's message, or "loaded".
    std::string load_message(const std::string& name, const std::string& bytes) const {
        std::ofstream(tmp_ / name, std::ios::binary) << bytes;
        try {
            load(tmp_ / name);
        } catch (const FileFormatError& e) {
            return e.what();
        }
        return "loaded";
    }
    fs::path tmp_;
};

std::unique_ptr<DataObject> load(const fs::path& p, const FileOptions& o) {
    return FileFormatRegistry::instance().read(p.string(), o);
}
void save(const DataObject& obj, const fs::path& p, const FileOptions& o = {}) {
    FileFormatRegistry::instance().write(obj, p.string(), o);
}

FileOptions ascii() {
    FileOptions o;
    o.binary = false;
    return o;
}
FileOptions triangles() {
    FileOptions o;
    o.force_triangles = true;
    return o;
}
FileOptions points() {
    FileOptions o;
    o.prefer_type = "PointCloud";
    return o;
}

MeshArrays arrays(const DataObject& obj) {
    if (auto* t = as_triangle_mesh(&obj)) return to_arrays(*t);
    if (auto* p = as_poly_mesh(&obj)) return to_arrays(*p);
    ADD_FAILURE() << "not a mesh: " << obj.type_name();
    return {};
}

// Vertices as in the file: copies made for non-manifold input (source
// index > 0) are not counted.
size_t source_vertices(const DataObject& obj) {
    size_t n = 0;
    auto count = [&](const auto& m) {
        for (auto vh : m.mesh().vertices()) n += m.mesh().property(m.vertex_source_index(), vh) == 0;
    };
    if (auto* t = as_triangle_mesh(&obj)) count(*t);
    if (auto* p = as_poly_mesh(&obj)) count(*p);
    return n;
}

size_t n_faces(const DataObject& obj) {
    if (auto* t = as_triangle_mesh(&obj)) return t->mesh().n_faces();
    if (auto* p = as_poly_mesh(&obj)) return p->mesh().n_faces();
    return 0;
}

struct Expected {
    const char* file;
    size_t vertices, faces;
    const char* type;
};

// Counts from ../shared/data/README.md (STL after exact welding, tristrips expanded).
const Expected kMeshes[] = {
    {"spot_quadrangulated.obj", 2930, 2928, "PolyMesh"},
    {"spot_control_mesh.obj", 188, 180, "PolyMesh"},
    {"spot_triangulated.obj", 2930, 5856, "TriangleMesh"},
    {"blub_triangulated.obj", 7106, 14208, "TriangleMesh"},
    {"bunny.off", 3485, 6966, "TriangleMesh"},
    {"cheburashka.off", 6669, 13334, "TriangleMesh"},
    {"decimated-knight.off", 502, 1000, "TriangleMesh"},
    {"fertility.off", 4494, 9000, "TriangleMesh"},
    {"3holes.off", 3596, 7200, "TriangleMesh"},
    {"ChineseDragon-10kv.off", 10000, 19994, "TriangleMesh"},
    {"beetle.obj", 1148, 2053, "TriangleMesh"},
    {"beetle-alt.obj", 19887, 38656, "TriangleMesh"},
    {"camelhead.off", 11381, 22704, "TriangleMesh"},
    {"elephant-with-holes.off", 2798, 4463, "TriangleMesh"},
    {"mech-holes-shark.off", 5246, 10192, "TriangleMesh"},
    {"mesh_with_border.off", 548, 1014, "TriangleMesh"},
    {"blobby_3cc.off", 1820, 3417, "TriangleMesh"},
    {"bones.off", 2154, 4204, "TriangleMesh"},
    {"stanford-bunny.obj", 35947, 69451, "TriangleMesh"},
    {"armadillo.obj", 43243, 86482, "TriangleMesh"},
    {"igea.ply", 134345, 268686, "TriangleMesh"},
    {"horse.ply", 48485, 96966, "TriangleMesh"},
    {"cow.ply", 2903, 5804, "TriangleMesh"},
    {"fandisk.obj", 6475, 12946, "TriangleMesh"},
    {"rocker-arm.off", 10044, 20088, "TriangleMesh"},
    {"aneurysm_data.stl", 10204, 20294, "TriangleMesh"},
    {"terrain_stl_data.stl", 1813, 3498, "TriangleMesh"},
    {"pig.stl", 8642, 16848, "TriangleMesh"},
    {"horse_quad.obj", 2400, 2398, "PolyMesh"},
    {"inspired_mesh_quads_Conjugate.off", 1749, 1633, "PolyMesh"},
    {"lion_vase_poly.off", 46206, 23105, "PolyMesh"},
    {"quadknot.obj", 1440, 1440, "PolyMesh"},
    {"torus_quad.off", 25, 25, "PolyMesh"},
    {"suzanne.obj", 507, 500, "PolyMesh"},
    {"two_spheres.obj", 1060, 2112, "TriangleMesh"},
    {"truck.obj", 2956, 4770, "TriangleMesh"},
    {"multibody.stl", 20, 32, "TriangleMesh"},
    {"soup.stl", 300, 100, "TriangleMesh"},
};

}  // namespace

TEST_F(FileIO, EveryMeshLoadsWithTheDocumentedCounts) {
    for (const auto& e : kMeshes) {
        SCOPED_TRACE(e.file);
        auto obj = load(kData / "meshes" / e.file);
        EXPECT_EQ(obj->type_name(), e.type);
        EXPECT_EQ(source_vertices(*obj), e.vertices);
        EXPECT_EQ(n_faces(*obj), e.faces);
    }
}

TEST_F(FileIO, PointClouds) {
    const std::pair<const char*, size_t> clouds[] = {{"building.ply", 100000}, {"b9_training.ply", 22300},
                                                     {"bun000.ply", 40256},    {"bun045.ply", 40097},
                                                     {"kitten.xyz", 5210},     {"points_agisoft.xyz", 100}};
    for (auto& [file, n] : clouds) {
        SCOPED_TRACE(file);
        auto obj = load(kData / "pointclouds" / file);
        auto* pc = as_point_cloud(obj.get());
        ASSERT_NE(pc, nullptr);
        EXPECT_EQ(pc->size(), n);
        EXPECT_EQ(pc->selection().size(), n);
    }
    auto building = load(kData / "pointclouds" / "building.ply");
    EXPECT_TRUE(as_point_cloud(building.get())->has_normals());
    auto b9 = load(kData / "pointclouds" / "b9_training.ply");
    EXPECT_TRUE(as_point_cloud(b9.get())->has_colors());
    {  // the first row's x, y, z (doubles) and red (uchar) straight from the file's bytes
        std::ifstream raw(kData / "pointclouds" / "b9_training.ply", std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(raw)), {});
        const size_t body = bytes.find("end_header\n") + 11;
        double xyz[3];
        std::memcpy(xyz, bytes.data() + body, sizeof xyz);
        const auto* b9pc = as_point_cloud(b9.get());
        for (size_t k = 0; k < 3; ++k) EXPECT_EQ(b9pc->positions()[k], xyz[k]) << k;
        EXPECT_FLOAT_EQ(b9pc->colors()[0], float(uint8_t(bytes[body + 24])) / 255.0f);
    }
    auto kitten = load(kData / "pointclouds" / "kitten.xyz");
    EXPECT_TRUE(as_point_cloud(kitten.get())->has_normals());
    EXPECT_FALSE(as_point_cloud(kitten.get())->has_colors());
    auto agisoft = load(kData / "pointclouds" / "points_agisoft.xyz");
    auto* ag = as_point_cloud(agisoft.get());
    EXPECT_TRUE(ag->has_colors());
    EXPECT_FALSE(ag->has_normals());
    EXPECT_NEAR(ag->colors()[0], 117.0 / 255.0, 1e-6);
    EXPECT_DOUBLE_EQ(ag->positions()[0], 665187.522077);
}

TEST_F(FileIO, PointCloudsAdoptTheReadersPoints) {
    MeshArrays a;
    a.points = {1, 2, 3, 4, 5, 6};
    a.vertex_normals = {0, 0, 1, 0, 1, 0};
    const double* points = a.points.data();
    const double* normals = a.vertex_normals.data();
    auto pc = io::point_cloud_from_arrays(std::move(a));
    EXPECT_EQ(pc->positions().data(), points);  // moved, not copied
    EXPECT_EQ(pc->normals().data(), normals);
    EXPECT_EQ(pc->selection(), std::vector<uint8_t>(2, 0));
    pc->resize(3);  // grown: the new point at the origin
    EXPECT_EQ(pc->positions(), (PointBuffer{1, 2, 3, 4, 5, 6, 0, 0, 0}));
    EXPECT_EQ(pc->normals().size(), 9u);
}

TEST_F(FileIO, AttributesAreRead) {
    auto horse = load(kData / "meshes" / "horse.ply");  // per-vertex normals in the file
    auto a = arrays(*horse);
    std::ifstream raw(kData / "meshes" / "horse.ply", std::ios::binary);
    EXPECT_EQ(a.n_vertices(), 48485u);
    auto comments = load(kData / "malformed" / "trimesh_comments.off");  // RGBA face colors
    auto* poly = as_poly_mesh(comments.get());
    ASSERT_NE(poly, nullptr);
    ASSERT_TRUE(poly->has_face_colors());
    EXPECT_NEAR(poly->mesh().color(OpenMesh::FaceHandle(0))[0], 1.0f, 1e-6);
    EXPECT_NEAR(poly->mesh().color(OpenMesh::FaceHandle(0))[3], 0.75f, 1e-6);
    auto spot = load(kData / "meshes" / "spot_triangulated.obj", triangles());
    EXPECT_EQ(spot->type_name(), "TriangleMesh");
    auto quads = load(kData / "meshes" / "spot_quadrangulated.obj", triangles());
    EXPECT_EQ(quads->type_name(), "TriangleMesh");
    EXPECT_EQ(n_faces(*quads), 2 * 2928u);
    auto as_points = load(kData / "meshes" / "bunny.off", points());
    EXPECT_EQ(as_points->type_name(), "PointCloud");
}

// Writes obj as path, reads it back and compares with the original.
void expect_round_trip(const DataObject& obj, const fs::path& path, const FileOptions& o, bool exact) {
    SCOPED_TRACE(path.filename().string() + (o.binary ? " binary" : " ascii"));
    save(obj, path, o);
    auto back = load(path);
    const MeshArrays a = arrays(obj), b = arrays(*back);
    ASSERT_EQ(b.n_faces(), a.n_faces());
    if (!exact) {  // STL: float coordinates, vertices renumbered by welding
        ASSERT_EQ(b.n_vertices(), a.n_vertices());
        for (size_t f = 0; f < a.n_faces(); ++f)
            for (int k = 0; k < 3; ++k)
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(a.points[3 * a.face_indices[3 * f + size_t(k)] + size_t(c)],
                                b.points[3 * b.face_indices[3 * f + size_t(k)] + size_t(c)], 1e-5);
        return;
    }
    EXPECT_EQ(b.points, a.points);
    EXPECT_EQ(b.face_offsets, a.face_offsets);
    EXPECT_EQ(b.face_indices, a.face_indices);
    EXPECT_EQ(back->type_name(), obj.type_name());
}

TEST_F(FileIO, MeshRoundTrips) {
    auto tri = load(kData / "meshes" / "bunny.off");
    auto poly = load(kData / "meshes" / "spot_control_mesh.obj");
    for (auto* obj : {tri.get(), poly.get()}) {
        expect_round_trip(*obj, tmp_ / "m.obj", {}, true);
        expect_round_trip(*obj, tmp_ / "m.off", {}, true);
        expect_round_trip(*obj, tmp_ / "m.ply", {}, true);
        expect_round_trip(*obj, tmp_ / "m.ply", ascii(), true);
        expect_round_trip(*obj, tmp_ / "m.om", {}, true);
    }
    expect_round_trip(*tri, tmp_ / "m.stl", {}, false);
    expect_round_trip(*tri, tmp_ / "m.stl", ascii(), false);
}

TEST_F(FileIO, ColorsRoundTrip) {
    auto mesh = load(kData / "malformed" / "trimesh_nancolor.obj");
    auto* t = as_triangle_mesh(mesh.get());
    ASSERT_NE(t, nullptr);
    ASSERT_TRUE(t->has_vertex_colors());
    const MeshArrays a = arrays(*mesh);
    for (float c : a.vertex_colors) EXPECT_TRUE(std::isfinite(c));  // nan colors become 0
    for (const char* ext : {"ply", "obj", "off", "om"}) {
        SCOPED_TRACE(ext);
        save(*mesh, tmp_ / (std::string("c.") + ext));
        const MeshArrays b = arrays(*load(tmp_ / (std::string("c.") + ext)));
        ASSERT_EQ(b.vertex_colors.size(), a.vertex_colors.size());
        for (size_t i = 0; i < a.vertex_colors.size(); ++i) EXPECT_NEAR(b.vertex_colors[i], a.vertex_colors[i], 0.5 / 255 + 1e-6);
    }
}

TEST_F(FileIO, PointCloudRoundTrips) {
    auto building = load(kData / "pointclouds" / "building.ply");
    auto agisoft = load(kData / "pointclouds" / "points_agisoft.xyz");
    for (auto [obj, name, o] : {std::tuple{building.get(), "p.ply", FileOptions{}},
                                std::tuple{building.get(), "p.ply", ascii()},
                                std::tuple{building.get(), "p.xyz", FileOptions{}},
                                std::tuple{agisoft.get(), "p.xyz", FileOptions{}},
                                std::tuple{agisoft.get(), "p.pts", FileOptions{}},
                                std::tuple{agisoft.get(), "p.ply", FileOptions{}}}) {
        SCOPED_TRACE(name);
        save(*obj, tmp_ / name, o);
        auto back = load(tmp_ / name);
        auto* a = as_point_cloud(obj);
        auto* b = as_point_cloud(back.get());
        ASSERT_NE(b, nullptr);
        EXPECT_EQ(b->positions(), a->positions());
        EXPECT_EQ(b->normals(), a->normals());
        ASSERT_EQ(b->colors().size(), a->colors().size());
        for (size_t i = 0; i < a->colors().size(); ++i) EXPECT_NEAR(b->colors()[i], a->colors()[i], 0.5 / 255 + 1e-6);
    }
    EXPECT_THROW(save(*building, tmp_ / "p.obj"), InvalidInput);
    auto mesh = load(kData / "meshes" / "bunny.off");
    EXPECT_THROW(save(*mesh, tmp_ / "m.xyz"), InvalidInput);
}

// What each malformed file should give: loaded (with vertex/face counts) or
// a FileFormatError whose message contains `error`.
struct MalformedCase {
    const char* file;
    const char* error;  // nullptr: loads
    size_t vertices = 0, faces = 0;
};

const MalformedCase kMalformed[] = {
    {"assimp_OutOfMemory.off", "353535235358 vertices"},
    {"assimp_box_UTF16BE.obj", "UTF-16"},
    {"assimp_box_longline.obj", nullptr, 8, 6},  // the 936-corner face revisits 1 2 3 4: kept once, as that quad
    {"assimp_box_without_lineending.obj", nullptr, 8, 6},
    {"assimp_empty.obj", "empty file"},
    {"assimp_empty.off", "empty file"},
    {"assimp_empty.ply", "empty file"},
    {"assimp_invalid.off", "line 2: header declares 3 vertices and 4 faces"},
    {"assimp_malformed.obj", "line 23: vertex index 12 out of range"},
    {"assimp_malformed2.obj", nullptr, 8, 5},  // the empty `f` is skipped with a warning
    {"assimp_number_formats.obj", "line 11: invalid number '3.1+e2'"},
    {"assimp_pond.0.ply", "byte 276: header declares 70051 vertex elements (31 bytes each) but only 2171512 bytes are left"},
    {"assimp_regr_3429812.obj", nullptr, 4, 3},
    {"triangle_with_empty_solid.stl", nullptr, 3, 1},
    {"triangle_with_two_solids.stl", nullptr, 6, 2},
    {"trimesh_comments.off", nullptr, 8, 6},
    {"trimesh_empty.stl", "no triangles"},
    {"trimesh_jacked.obj", nullptr, 8, 12},
    {"trimesh_nancolor.obj", nullptr, 8, 12},
    {"trimesh_negative_indices.obj", nullptr, 8, 6},
    {"trimesh_notenoughindices.obj", nullptr, 3, 1},
    {"trimesh_obj_wireframe.obj", nullptr, 8, 0},  // only `l` lines: the vertices, no faces
    {"trimesh_obj_with_no_face_in_chunk.obj", nullptr, 3, 1},
    {"trimesh_ply_empty_header.ply", "no vertex element"},
    {"trimesh_points_emptyface.ply", nullptr, 1024, 0},  // a point cloud
    {"trimesh_singlevn.obj", nullptr, 4, 2},
    {"trimesh_stl_empty_bin.stl", "no triangles"},
    {"trimesh_whitespace.off", nullptr, 8, 6},
};

TEST_F(FileIO, MalformedSuite) {
    std::set<std::string> covered;
    for (const auto& c : kMalformed) {
        SCOPED_TRACE(c.file);
        covered.insert(c.file);
        const fs::path p = kData / "malformed" / c.file;
        if (c.error) {
            try {
                load(p);
                ADD_FAILURE() << "loaded, expected an error containing '" << c.error << "'";
            } catch (const FileFormatError& e) {
                const std::string msg = e.what();
                EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
                EXPECT_NE(msg.find(c.error), std::string::npos) << msg;
            }
            continue;
        }
        auto obj = load(p);
        if (auto* pc = as_point_cloud(obj.get())) {
            EXPECT_EQ(pc->size(), c.vertices);
            continue;
        }
        EXPECT_EQ(source_vertices(*obj), c.vertices);
        EXPECT_EQ(n_faces(*obj), c.faces);
    }
    for (auto& e : fs::directory_iterator(kData / "malformed")) {
        const std::string ext = e.path().extension().string();
        if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl") {
            EXPECT_TRUE(covered.count(e.path().filename().string())) << e.path() << " has no expectation";
        }
    }
}

TEST_F(FileIO, ErrorsNameLineOrByte) {
    EXPECT_NE(load_message("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n").find(":line 4: invalid face index 'x'"), std::string::npos);
    EXPECT_NE(load_message("b.obj", "v 0 0\n").find(":line 1: vertex needs 3 coordinates"), std::string::npos);
    EXPECT_NE(load_message("c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").find(":line 6: vertex index 7 out of range"),
              std::string::npos);
    EXPECT_NE(load_message("d.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                               "end_header\n0 0 zz\n").find(":line 8: invalid number 'zz'"), std::string::npos);
    EXPECT_NE(load_message("e.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nbogus line\nend_header\n")
                  .find(":line 5: unexpected header line"), std::string::npos);
    EXPECT_NE(load_message("f.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n")
                  .find(":line 2: facet with 2 vertices"), std::string::npos);
    EXPECT_NE(load_message("g.xyz", "0 0 0\n1 1\n").find(":line 2: 2 columns"), std::string::npos);
    EXPECT_NE(load_message("h.om", std::string("OMT\x02\xff\xff\xff\x7f\0\0\0\0\0\0\0\0", 16)).find("more than a 16-byte file"), std::string::npos);
    EXPECT_NE(load_message("i.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3").find("loaded"), std::string::npos);
    EXPECT_NE(load_message("j.off", "# a comment first\nOFF 3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2").find("loaded"), std::string::npos);
    EXPECT_THROW(load(tmp_ / "missing.obj"), FileFormatError);
}

TEST_F(FileIO, LyingCountsDoNotAllocate) {
    // Binary PLY claiming 4 billion vertices, STL claiming 4 billion triangles.
    std::ofstream(tmp_ / "lie.ply", std::ios::binary)
        << "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
           "property float z\nelement face 4000000000\nproperty list uchar int vertex_indices\nend_header\n";
    EXPECT_THROW(load(tmp_ / "lie.ply"), FileFormatError);
    std::string stl(84, '\0');
    stl[80] = stl[81] = stl[82] = char(0xff);
    std::ofstream(tmp_ / "lie.stl", std::ios::binary) << stl;
    EXPECT_THROW(load(tmp_ / "lie.stl"), FileFormatError);
    std::ofstream(tmp_ / "lie.off") << "OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    EXPECT_THROW(load(tmp_ / "lie.off"), FileFormatError);
    std::ofstream(tmp_ / "lie2.ply", std::ios::binary)
        << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n"
        << std::string(36, '\0') << "\xff\xff\xff\x7f";
    EXPECT_THROW(load(tmp_ / "lie2.ply"), FileFormatError);
}

// Every prefix of a file either loads or throws FileFormatError; binary
// formats with counts must throw.
TEST_F(FileIO, TruncatedFiles) {
    auto mesh = load(kData / "meshes" / "cow.ply");
    save(*mesh, tmp_ / "cow.om");
    save(*mesh, tmp_ / "cow.stl");
    save(*mesh, tmp_ / "cow_ascii.ply", ascii());
    struct Source {
        fs::path path;
        bool must_fail;
    };
    const Source sources[] = {
        {kData / "meshes" / "cow.ply", true},         {kData / "meshes" / "horse.ply", true},
        {kData / "meshes" / "torus_quad.off", false}, {kData / "meshes" / "spot_control_mesh.obj", false},
        {kData / "meshes" / "soup.stl", true},        {kData / "meshes" / "multibody.stl", false},
        {kData / "pointclouds" / "points_agisoft.xyz", false}, {tmp_ / "cow.stl", true},
        {tmp_ / "cow_ascii.ply", false},               {tmp_ / "cow.om", false}  /* OpenMesh reads some cut trailing chunks quietly */,
    };
    for (const auto& s : sources) {
        std::ifstream in(s.path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::vector<size_t> cuts;
        for (size_t i = 0; i < 48 && i < bytes.size(); ++i) cuts.push_back(i);
        for (size_t k = 1; k < 64; ++k) cuts.push_back(bytes.size() * k / 64);
        cuts.push_back(bytes.size() - 1);
        for (size_t cut : cuts) {
            SCOPED_TRACE(s.path.filename().string() + " cut at " + std::to_string(cut));
            const fs::path p = tmp_ / ("cut_" + s.path.filename().string());
            std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(cut));
            try {
                auto obj = load(p);
                EXPECT_FALSE(s.must_fail) << "a truncated file loaded";
            } catch (const FileFormatError& e) {
                EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
            }
        }
    }
}

TEST_F(FileIO, FailedSaveKeepsTheOldFile) {
    auto mesh = load(kData / "meshes" / "bunny.off");
    save(*mesh, tmp_ / "keep.off");
    const auto size = fs::file_size(tmp_ / "keep.off");
    auto cloud = load(kData / "pointclouds" / "kitten.xyz");
    EXPECT_ANY_THROW(save(*cloud, tmp_ / "keep.off"));
    EXPECT_EQ(fs::file_size(tmp_ / "keep.off"), size);
}

// build_mesh writes manifold connectivity directly; it must equal what
// OpenMesh's add_face builds, halfedge for halfedge.
template <class Obj>
void expect_same_as_add_face(const Obj& obj, const MeshArrays& a, bool file_normals) {
    typename Obj::Mesh ref;
    for (size_t v = 0; v < a.n_vertices(); ++v) ref.add_vertex({a.points[3 * v], a.points[3 * v + 1], a.points[3 * v + 2]});
    for (size_t f = 0; f < a.n_faces(); ++f) {
        std::vector<OpenMesh::VertexHandle> hs;
        for (uint32_t i = a.face_offsets[f]; i < a.face_offsets[f + 1]; ++i) hs.emplace_back(int(a.face_indices[i]));
        ASSERT_TRUE(ref.add_face(hs).is_valid());
    }
    const auto& m = obj.mesh();
    ASSERT_EQ(m.n_edges(), ref.n_edges());
    ASSERT_EQ(m.n_faces(), ref.n_faces());
    for (auto h : ref.halfedges()) {
        const OpenMesh::HalfedgeHandle g(h.idx());
        ASSERT_EQ(m.to_vertex_handle(g).idx(), ref.to_vertex_handle(h).idx());
        ASSERT_EQ(m.face_handle(g).idx(), ref.face_handle(h).idx());
        ASSERT_EQ(m.next_halfedge_handle(g).idx(), ref.next_halfedge_handle(h).idx());
        ASSERT_EQ(m.prev_halfedge_handle(g).idx(), ref.prev_halfedge_handle(h).idx());
    }
    for (auto v : ref.vertices()) {
        const OpenMesh::VertexHandle w(v.idx());
        ASSERT_EQ(m.is_boundary(w), ref.is_boundary(v));
        ASSERT_EQ(m.valence(w), ref.valence(v));
    }
    for (auto f : ref.faces()) ASSERT_EQ(m.halfedge_handle(OpenMesh::FaceHandle(f.idx())).idx(), ref.halfedge_handle(f).idx());
    ref.request_face_normals();
    ref.request_vertex_normals();
    ref.update_normals();
    for (auto f : ref.faces())
        for (int i = 0; i < 3; ++i) ASSERT_EQ(m.normal(OpenMesh::FaceHandle(f.idx()))[i], ref.normal(f)[i]);
    if (file_normals) return;
    for (auto v : ref.vertices())
        for (int i = 0; i < 3; ++i) ASSERT_NEAR(m.normal(OpenMesh::VertexHandle(v.idx()))[i], ref.normal(v)[i], 1e-12);
}

TEST_F(FileIO, DirectBuildMatchesAddFace) {
    // The larger ones (over 2^16 corners) take the parallel path of the direct build.
    for (const char* file : {"bunny.off", "camelhead.off", "elephant-with-holes.off", "spot_quadrangulated.obj", "suzanne.obj",
                             "armadillo.obj", "lion_vase_poly.off", "horse.ply", "stanford-bunny.obj", "aneurysm_data.stl"}) {
        SCOPED_TRACE(file);
        auto obj = load(kData / "meshes" / file);
        const MeshArrays a = arrays(*obj);
        const bool file_normals = std::string(file) == "suzanne.obj" || std::string(file) == "horse.ply";  // vn lines, nx ny nz
        if (auto* t = as_triangle_mesh(obj.get())) expect_same_as_add_face(*t, a, file_normals);
        if (auto* p = as_poly_mesh(obj.get())) expect_same_as_add_face(*p, a, file_normals);
    }
}

// Two closed tetrahedra sharing only vertex 0: two fans at one vertex, no
// boundary. add_face cannot represent it: the shared vertex is split, one
// copy per fan, and both tetrahedra stay closed.
TEST_F(FileIO, TwoClosedFansAtOneVertexAreSplit) {
    std::ofstream(tmp_ / "bowtie.off") << "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                                          "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
                                          "3 0 5 4\n3 0 4 6\n3 0 6 5\n3 4 5 6\n";
    auto obj = load(tmp_ / "bowtie.off");
    auto* t = as_triangle_mesh(obj.get());
    ASSERT_NE(t, nullptr);
    const auto& m = t->mesh();
    EXPECT_EQ(m.n_faces(), 8u);
    EXPECT_EQ(source_vertices(*obj), 7u);
    ASSERT_EQ(m.n_vertices(), 8u);
    EXPECT_EQ(m.property(t->vertex_source_index(), OpenMesh::VertexHandle(7)), 1);  // a copy of vertex 0
    EXPECT_EQ(m.point(OpenMesh::VertexHandle(7)), m.point(OpenMesh::VertexHandle(0)));
    for (auto v : m.vertices()) EXPECT_FALSE(m.is_boundary(v));
    for (auto v : m.vertices()) EXPECT_EQ(m.valence(v), 3u);
}

// A large closed mesh (parallel path) with a closed tetrahedron glued to
// a vertex in the first and one in the last vertex chunk: both vertices
// are split, in vertex order. One more face on an existing edge (three
// faces there) sends the whole build to add_face, which copies that
// face's vertices.
TEST_F(FileIO, LargeMeshNonManifoldVerticesAndEdges) {
    const MeshArrays horse = arrays(*load(kData / "meshes" / "horse.ply"));
    const uint32_t nv = uint32_t(horse.n_vertices()), nf = uint32_t(horse.n_faces());
    auto plain = build_triangle_mesh(horse);
    for (auto v : plain->mesh().vertices()) ASSERT_FALSE(plain->mesh().is_boundary(v));
    MeshArrays a = horse;
    a.vertex_normals.clear();  // the vertices added below have none
    const uint32_t apex[2] = {0, nv - 1};
    for (int t = 0; t < 2; ++t) {
        const uint32_t w = uint32_t(a.n_vertices());
        for (int i = 0; i < 3; ++i) {
            double p[3];
            for (int d = 0; d < 3; ++d) p[d] = a.points[3 * apex[t] + d] + (i == d ? 0.01 : 0.0);
            a.points.insert(a.points.end(), p, p + 3);
        }
        for (uint32_t f : {apex[t], w + 1, w, apex[t], w, w + 2, apex[t], w + 2, w + 1, w, w + 1, w + 2}) a.face_indices.push_back(f);
        for (int f = 0; f < 4; ++f) a.face_offsets.push_back(uint32_t(a.face_indices.size() - 9 + 3 * f));
    }
    LoadRepairs report;
    auto obj = build_triangle_mesh(a, &report);
    const auto& m = obj->mesh();
    ASSERT_EQ(m.n_vertices(), nv + 6 + 2);
    ASSERT_EQ(m.n_faces(), nf + 8);
    EXPECT_EQ(report.split_vertices, 2u);
    for (int t = 0; t < 2; ++t) {
        const OpenMesh::VertexHandle copy{int(nv + 6 + t)}, orig{int(apex[t])};  // not (): a vexing parse
        EXPECT_EQ(m.property(obj->vertex_source_index(), copy), int(apex[t]) + 1);
        EXPECT_EQ(m.valence(copy), 3u);
        EXPECT_EQ(m.valence(orig), plain->mesh().valence(orig));
        for (uint32_t f = nf + 4 * t; f < nf + 4 * t + 3; ++f) {  // the tetrahedron's faces at the apex use the copy
            std::vector<int> fv;
            for (auto v : m.fv_range(OpenMesh::FaceHandle(int(f)))) fv.push_back(v.idx());
            EXPECT_NE(std::find(fv.begin(), fv.end(), copy.idx()), fv.end());
        }
    }
    for (auto v : m.vertices()) EXPECT_FALSE(m.is_boundary(v));

    MeshArrays b = horse;  // a second copy of face 0: its edges get three faces
    for (int i = 0; i < 3; ++i) b.face_indices.push_back(horse.face_indices[size_t(i)]);
    b.face_offsets.push_back(uint32_t(b.face_indices.size()));
    LoadRepairs rb;
    auto three = build_triangle_mesh(b, &rb);
    EXPECT_EQ(three->mesh().n_faces(), nf + 1);
    EXPECT_EQ(three->mesh().n_vertices(), nv + 3);
    EXPECT_EQ(rb.split_vertices, 3u);
}

// Two triangles touching at one vertex: two open fans, which OpenMesh
// represents as they are (no split).
TEST_F(FileIO, TouchingTrianglesShareTheirVertex) {
    std::ofstream(tmp_ / "touch.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nf 1 2 3\nf 1 4 5\n";
    auto obj = load(tmp_ / "touch.obj");
    auto* t = as_triangle_mesh(obj.get());
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->mesh().n_vertices(), 5u);
    EXPECT_EQ(t->mesh().n_faces(), 2u);
    for (auto v : t->mesh().vertices()) EXPECT_TRUE(t->mesh().is_boundary(v));
}

// Deterministic mutation fuzzing: flipped, inserted and deleted bytes in
// small real files of every format must load or raise FileFormatError.
// (Not OM: OpenMesh's own OM reader asserts on corrupted chunk headers;
// truncated OM files are covered by TruncatedFiles.)
TEST_F(FileIO, MutatedFilesNeverCrash) {
    auto mesh = load(kData / "meshes" / "torus_quad.off");
    save(*mesh, tmp_ / "seed_bin.ply");
    save(*mesh, tmp_ / "seed_ascii.ply", ascii());
    save(*mesh, tmp_ / "seed.obj");
    save(*mesh, tmp_ / "seed_bin.stl");
    save(*mesh, tmp_ / "seed_ascii.stl", ascii());
    const fs::path seeds[] = {kData / "meshes" / "torus_quad.off", tmp_ / "seed_bin.ply", tmp_ / "seed_ascii.ply",
                              tmp_ / "seed.obj", tmp_ / "seed_bin.stl", tmp_ / "seed_ascii.stl",
                              kData / "malformed" / "trimesh_comments.off", kData / "pointclouds" / "points_agisoft.xyz"};
    uint64_t state = 0x9E3779B97F4A7C15ull;
    auto rnd = [&](uint64_t n) {
        state ^= state << 13, state ^= state >> 7, state ^= state << 17;
        return size_t(state % n);
    };
    const char interesting[] = {'0', '9', '-', '.', 'e', ' ', '\n', '\0', '\xff', '/', '#', 'f', 'v'};
    for (const auto& seed : seeds) {
        std::ifstream in(seed, std::ios::binary);
        const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        for (int round = 0; round < 150; ++round) {
            std::string bytes = original;
            for (int m = 0, n = 1 + int(rnd(4)); m < n && !bytes.empty(); ++m) {
                const size_t at = rnd(bytes.size());
                switch (rnd(3)) {
                    case 0: bytes[at] = rnd(2) ? interesting[rnd(sizeof interesting)] : char(rnd(256)); break;
                    case 1: bytes.insert(at, 1, interesting[rnd(sizeof interesting)]); break;
                    default: bytes.erase(at, 1 + rnd(8)); break;
                }
            }
            const fs::path p = tmp_ / ("fuzz" + seed.extension().string());
            std::ofstream(p, std::ios::binary) << bytes;
            SCOPED_TRACE(seed.filename().string() + " round " + std::to_string(round));
            try {
                load(p);
            } catch (const FileFormatError&) {
            }
        }
    }
}

// Binary STL whose header starts with "solid" and that has bytes after the
// triangles: not ASCII, read as binary.
TEST_F(FileIO, BinaryStlStartingWithSolid) {
    auto mesh = load(kData / "meshes" / "soup.stl");
    save(*mesh, tmp_ / "b.stl");
    std::ifstream in(tmp_ / "b.stl", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.replace(0, 5, "solid");
    bytes += "trailing garbage";
    std::ofstream(tmp_ / "solid_binary.stl", std::ios::binary) << bytes;
    auto back = load(tmp_ / "solid_binary.stl");
    EXPECT_EQ(n_faces(*back), 100u);
}

TEST_F(FileIO, AttributeArraysOfTheWrongSizeAreRejected) {
    MeshArrays a;
    a.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    a.face_indices = {0, 1, 2, 0, 2, 3};
    a.face_offsets = {0, 3, 6};
    EXPECT_EQ(build_triangle_mesh(a)->mesh().n_faces(), 2u);
    auto rejects = [&](MeshArrays b, const std::string& what) {
        try {
            build_mesh(b, false);
            ADD_FAILURE() << what << ": no error";
        } catch (const InvalidInput& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    MeshArrays b = a;
    b.face_colors.assign(4, 1.0f);  // one face's worth for two faces
    rejects(b, "face colors given for 1 faces, the mesh has 2");
    b = a;
    b.vertex_colors.assign(4 * 5, 1.0f);
    rejects(b, "vertex colors given for 5 vertices, the mesh has 4");
    b = a;
    b.vertex_normals.assign(3, 0.0);
    rejects(b, "vertex normals given for 1 vertices");
    b = a;
    b.corner_texcoords.assign(2 * 5, 0.0f);
    rejects(b, "corner texcoords given for 5 face corners, the mesh has 6");
    b = a;
    b.face_offsets = {0, 3, 5};
    rejects(b, "face offsets do not span the face indices");
}

// A w x h grid (two triangles per cell) as a binary PLY, to check the PLY
// reader's fast paths (fixed-size vertex rows in one pass, faces as
// `list uchar int|uint` triangles in parallel chunks) against its general
// reader, which other list types take.
namespace {

struct GridPly {
    int w = 2, h = 66000;  // 132000 vertices, 131998 faces: two parallel chunks of each
    bool big = false;
    std::string coord = "float";   // type of x, y, z
    bool extras = false;           // nx before x, red between y and z, a double after z
    std::string list = "uchar int";  // count and index types of vertex_indices
    // Corners of face f, editable (a count other than 3, a bad index).
    std::function<void(size_t f, std::vector<int64_t>& corners)> edit;

    size_t n_vertices() const { return size_t(w) * size_t(h); }
    size_t n_faces() const { return 2 * size_t(w - 1) * size_t(h - 1); }
    double coordinate(size_t v, int axis) const {  // exact in float: multiples of 1/4 below 2^16
        const double c[3] = {double(v % size_t(w)), 0.25 * double(v / size_t(w)), 0.5 * double((v * 7) % 13)};
        return c[axis];
    }
    std::string header_text() const {
        std::string s = std::string("ply\nformat binary_") + (big ? "big" : "little") + "_endian 1.0\nelement vertex " +
                        std::to_string(n_vertices()) + "\n";
        if (extras) s += "property float nx\n";
        s += "property " + coord + " x\nproperty " + coord + " y\n";
        if (extras) s += "property uchar red\n";
        s += "property " + coord + " z\n";
        if (extras) s += "property double quality\n";
        return s + "element face " + std::to_string(n_faces()) + "\nproperty list " + list +
               " vertex_indices\nend_header\n";
    }
    size_t vertex_bytes() const {
        const size_t c = coord == "double" ? 8 : 4;
        return n_vertices() * (3 * c + (extras ? 4 + 1 + 8 : 0));
    }
    std::string bytes() const {
        std::string out = header_text();
        auto put = [&](const std::string& type, double v) {
            char b[8];
            size_t n = 0;
            auto raw = [&](auto x) {
                n = sizeof x;
                std::memcpy(b, &x, n);
            };
            if (type == "float") raw(float(v));
            else if (type == "double") raw(v);
            else if (type == "uchar") raw(uint8_t(v));
            else if (type == "int") raw(int32_t(v));
            else if (type == "uint") raw(uint32_t(int64_t(v)));
            else ADD_FAILURE() << type;
            if (big) std::reverse(b, b + n);
            out.append(b, n);
        };
        for (size_t v = 0; v < n_vertices(); ++v) {
            if (extras) put("float", 1.0);
            put(coord, coordinate(v, 0));
            put(coord, coordinate(v, 1));
            if (extras) put("uchar", double(v % 256));
            put(coord, coordinate(v, 2));
            if (extras) put("double", -double(v));
        }
        const std::string count_type = list.substr(0, list.find(' ')), index_type = list.substr(list.find(' ') + 1);
        size_t f = 0;
        for (int j = 0; j + 1 < h; ++j)
            for (int i = 0; i + 1 < w; ++i) {
                const int64_t a = int64_t(j) * w + i, b = a + 1, c = a + w, d = c + 1;
                for (std::vector<int64_t> corners : {std::vector<int64_t>{a, b, d}, std::vector<int64_t>{a, d, c}}) {
                    if (edit) edit(f, corners);
                    put(count_type, double(corners.size()));
                    for (int64_t k : corners) put(index_type, double(k));
                    ++f;
                }
            }
        return out;
    }
};

// Loads g as written and with `list int int` (the general reader): the same
// arrays, and the coordinates that were written.
void expect_fast_equals_general(const GridPly& g, const fs::path& dir, size_t expected_faces) {
    GridPly general = g;
    general.list = "int int";
    std::ofstream(dir / "fast.ply", std::ios::binary) << g.bytes();
    std::ofstream(dir / "general.ply", std::ios::binary) << general.bytes();
    const MeshArrays a = arrays(*load(dir / "fast.ply")), b = arrays(*load(dir / "general.ply"));
    ASSERT_EQ(a.n_vertices(), g.n_vertices());
    EXPECT_EQ(a.n_faces(), expected_faces);
    EXPECT_TRUE(a.points == b.points);
    EXPECT_EQ(a.face_offsets, b.face_offsets);
    EXPECT_EQ(a.face_indices, b.face_indices);
    EXPECT_EQ(a.vertex_normals, b.vertex_normals);
    EXPECT_EQ(a.vertex_colors, b.vertex_colors);
    size_t wrong = 0;
    for (size_t v = 0; v < g.n_vertices(); ++v)
        for (int k = 0; k < 3; ++k) wrong += a.points[3 * v + size_t(k)] != g.coordinate(v, k);
    EXPECT_EQ(wrong, 0u);
}

}  // namespace

TEST_F(FileIO, PlyFastPathsMatchTheGeneralReader) {
    GridPly g;  // little endian float, several chunks
    expect_fast_equals_general(g, tmp_, g.n_faces());
    g.list = "uchar uint";
    expect_fast_equals_general(g, tmp_, g.n_faces());
    GridPly small;  // one chunk; big endian, doubles, extra vertex properties around x, y, z
    small.w = 9;
    small.h = 7;
    for (bool big : {false, true})
        for (const char* coord : {"float", "double"})
            for (bool extras : {false, true}) {
                small.big = big;
                small.coord = coord;
                small.extras = extras;
                SCOPED_TRACE(std::string(coord) + (big ? " big" : " little") + (extras ? " extras" : ""));
                expect_fast_equals_general(small, tmp_, small.n_faces());
            }
}

// Counts other than 3 in the middle of a big face block: the fast path
// gives the block back to the general reader, which reads it as always.
TEST_F(FileIO, PlyFastPathFallsBackOnOtherCounts) {
    GridPly g;
    g.edit = [](size_t f, std::vector<int64_t>& c) {
        if (f == 100000) c.pop_back();  // a 2-corner face: skipped
    };
    expect_fast_equals_general(g, tmp_, g.n_faces() - 1);
    g.edit = [](size_t f, std::vector<int64_t>& c) {
        if (f == 80000) c.push_back(c[0] + 2);  // a cell's first triangle (a, b, d) becomes its quad (a, b, d, c)
        if (f == 80001) c.clear();              // and its second one an empty face (skipped)
    };
    expect_fast_equals_general(g, tmp_, g.n_faces() - 1);
    EXPECT_EQ(load(tmp_ / "fast.ply")->type_name(), "PolyMesh");
}

// The fast path also tells the mesh build whether every triangle has three
// distinct vertices (so that nothing is scanned twice). One repeated
// corner, in each pair of positions, in rows read by its vector loop and in
// the last rows of the two chunks (its scalar loop), must still be dropped
// by the build as the general reader's arrays are.
TEST_F(FileIO, PlyFastPathFindsRepeatedCorners) {
    GridPly g;
    const size_t n = g.n_faces(), chunk_end = n / 2;  // two chunks: [0, n/2), [n/2, n)
    const std::vector<std::pair<size_t, std::pair<int, int>>> cases = {
        {10, {1, 0}}, {70000, {0, 2}}, {chunk_end - 1, {2, 1}}, {n - 1, {2, 0}}, {chunk_end, {1, 2}}};
    for (const auto& [face, pair] : cases) {
        const auto [to, from] = pair;
        SCOPED_TRACE("face " + std::to_string(face));
        g.edit = [face = face, to = to, from = from](size_t f, std::vector<int64_t>& c) {
            if (f == face) c[size_t(to)] = c[size_t(from)];
        };
        expect_fast_equals_general(g, tmp_, n - 1);
    }
    g.edit = nullptr;  // and a clean grid keeps every face
    expect_fast_equals_general(g, tmp_, n);
}

TEST_F(FileIO, PlyFastPathKeepsTheGeneralErrors) {
    auto message = [&](const GridPly& g, size_t cut = 0) {
        std::string bytes = g.bytes();
        if (cut) bytes.resize(cut);
        return load_message("e.ply", bytes);
    };
    GridPly g;
    auto faces_at = [&] { return g.header_text().size() + g.vertex_bytes(); };
    const std::string of_faces = " in face 120000 of 131998";
    // The byte is that of the face's first index (after its count), as the general reader reports it.
    const std::string at = ":byte " + std::to_string(faces_at() + 13 * 120000 + 1) + ": vertex index ";
    for (int64_t bad : {int64_t(132000), int64_t(-1), int64_t(INT32_MIN)}) {
        g.edit = [bad](size_t f, std::vector<int64_t>& c) {
            if (f == 120000) c[1] = bad;
        };
        const std::string expected = at + std::to_string(bad) + " out of range (132000 vertices)" + of_faces;
        EXPECT_NE(message(g).find(expected), std::string::npos) << message(g);
    }
    g.list = "uchar uint";  // one header byte more
    g.edit = [](size_t f, std::vector<int64_t>& c) {
        if (f == 120000) c[2] = 0xffffffff;
    };
    const std::string at_uint = ":byte " + std::to_string(faces_at() + 13 * 120000 + 1) + ": vertex index ";
    EXPECT_NE(message(g).find(at_uint + "4294967295 out of range (132000 vertices)" + of_faces), std::string::npos)
        << message(g);
    g.edit = nullptr;
    // Cut inside the face block (the fast path does not start): the byte where the indices stop.
    const size_t cut = faces_at() + 13 * 70000 + 5;
    const std::string truncated = ":byte " + std::to_string(cut - 4) + ": unexpected end of file while reading face indices";
    EXPECT_NE(message(g, cut).find(truncated), std::string::npos) << message(g, cut);
}

// Float vertex indices beyond int64 (the PLY fuzzer's UBSan find:
// converting them was undefined) are errors naming the face.
TEST_F(FileIO, PlyHugeFloatIndicesAreErrors) {
    auto message = [&](float index) {
        std::string bytes =
            "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n" +
            std::string(36, '\0') + "\x03";
        const float row[3] = {index, 1.0f, 2.0f};
        bytes.append(reinterpret_cast<const char*>(row), sizeof row);
        return load_message("f.ply", bytes);
    };
    EXPECT_EQ(message(0.0f), "loaded");
    const std::string range = " out of range (3 vertices) in face 0 of 1";
    EXPECT_NE(message(1e30f).find("vertex index 9223372036854775807" + range), std::string::npos) << message(1e30f);
    EXPECT_NE(message(-1e30f).find("vertex index -9223372036854775808" + range), std::string::npos) << message(-1e30f);
    EXPECT_NE(message(std::nanf("")).find("vertex index -9223372036854775808" + range), std::string::npos);
}

// OBJ and OFF are parsed in parallel runs of whole lines (text_chunks.h:
// 64 KiB at least each, a few per thread). These files, megabytes of a
// grid with known arrays, take several runs: the arrays must come out
// exactly as built, and an error must name its line wherever the cuts
// fall (checked at the cuts of 2 to 8 runs, so on any thread count).
#include <array>
#include <cstdio>

#include "openflipper/core/logger.h"
#include "openflipper/types/pending_mesh.h"

namespace {

// The arrays of a loaded mesh as parsed (the halfedge mesh is not built).
MeshArrays parsed_arrays(const DataObject& obj) {
    MeshArrays out;
    const auto copy = [&](const PendingMesh& p) { out = p.arrays; };
    const bool pending = as_triangle_mesh(&obj) ? as_triangle_mesh(&obj)->with_pending(copy)
                                                : as_poly_mesh(&obj) && as_poly_mesh(&obj)->with_pending(copy);
    EXPECT_TRUE(pending) << "not a pending mesh";
    return out;
}

void expect_same_arrays(const MeshArrays& got, const MeshArrays& want) {
    EXPECT_EQ(got.n_vertices(), want.n_vertices());
    EXPECT_TRUE(got.points == want.points);
    EXPECT_EQ(got.face_offsets, want.face_offsets);
    EXPECT_EQ(got.face_indices, want.face_indices);
    EXPECT_EQ(got.vertex_normals, want.vertex_normals);
    EXPECT_EQ(got.vertex_colors, want.vertex_colors);
    EXPECT_EQ(got.face_colors, want.face_colors);
    EXPECT_EQ(got.vertex_texcoords, want.vertex_texcoords);
    EXPECT_EQ(got.corner_texcoords, want.corner_texcoords);
}

// Warnings logged while f runs.
template <class F>
std::vector<std::string> warnings_of(F&& f) {
    std::vector<std::string> w;
    const int id = Logger::instance().add_sink([&](const LogRecord& r) {
        if (r.level == LogLevel::Warning) w.push_back(r.message);
    });
    f();
    Logger::instance().remove_sink(id);
    return w;
}

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

// A w x h grid written row by row: a row's vertex lines, then the faces
// between it and the row before, so relative indices reach into earlier
// runs; quads and triangles, comment, group and blank lines among them.
struct TextGrid {
    int w = 100, h = 300;
    bool crlf = false;
    bool normals = false, texcoords = false;  // OBJ: vn / vt lines (v//vn or v/vt/vn corners)
    bool short_faces = false;                 // two-corner faces now and then (skipped, with a warning)
    bool quads = true;                        // false: triangles only
    // Corners of kept face f, editable before it is written (a repeated corner).
    std::function<void(size_t f, std::vector<size_t>& corners)> edit;

    std::string text;  // the file
    MeshArrays want;   // what parsing it must give
    size_t n_short = 0, first_short_line = 0;
    size_t line = 1;   // lines written so far + 1
    size_t body_at = 0, faces_at = 0;  // OFF: where the vertex and the face records start

    size_t n(int i, int j) const { return size_t(j) * size_t(w) + size_t(i); }
    std::array<double, 3> point(int i, int j) const { return {0.25 * i, 0.5 * j, 0.125 * ((i * 7 + j * 3) % 13)}; }
    std::array<double, 3> normal(int i, int j) const { return {0.5 * (i % 4), 0.25 * (j % 8), 1.0}; }
    std::array<float, 4> color(int i, int j) const { return {0.25f * float(i % 5), 0.5f * float(j % 3), 1.0f, 1.0f}; }
    bool colored(int j) const { return j >= h / 2; }  // only the second half: the first half's runs have none
    bool quad(int i, int j) const { return quads && (i + j) % 3 == 0; }

    void put(const std::string& s) {
        text += s;
        text += crlf ? "\r\n" : "\n";
        ++line;
    }
    void junk(int j, bool groups) {
        if (j % 7 == 0) put("# row " + std::to_string(j));
        if (j % 11 == 0) put("");
        if (groups && j % 13 == 0) put("g row" + std::to_string(j));
    }
    // c as edit leaves it (the face's corners in the file), added to want.
    std::vector<size_t> face(std::vector<size_t> c) {
        if (edit) edit(want.n_faces(), c);
        for (size_t v : c) want.face_indices.push_back(uint32_t(v));
        want.face_offsets.push_back(uint32_t(want.face_indices.size()));
        return c;
    }
};

TextGrid grid_obj(TextGrid g) {
    g.want.face_offsets = {0};
    for (int j = 0; j < g.h; ++j) {
        g.junk(j, true);
        for (int i = 0; i < g.w; ++i) {
            const auto p = g.point(i, j);
            std::string v = (i % 17 == 5 ? "  v " : "v ") + fmt(p[0]) + " " + fmt(p[1]) + " " + fmt(p[2]);
            g.want.points.insert(g.want.points.end(), p.begin(), p.end());
            if (g.colored(j)) {
                const auto c = g.color(i, j);
                for (int k = 0; k < 3; ++k) v += " " + fmt(c[size_t(k)]);
            }
            g.put(v + (i % 19 == 3 ? " # a comment" : ""));
            if (g.normals) {
                const auto nv = g.normal(i, j);
                g.put("vn " + fmt(nv[0]) + " " + fmt(nv[1]) + " " + fmt(nv[2]));
                g.want.vertex_normals.insert(g.want.vertex_normals.end(), nv.begin(), nv.end());
            }
            if (g.texcoords) {
                g.put("vt " + fmt(0.25 * i) + " " + fmt(0.125 * j));
                g.want.vertex_texcoords.insert(g.want.vertex_texcoords.end(), {0.25f * float(i), 0.125f * float(j)});
            }
        }
        if (j == 0) continue;
        const size_t defined = g.n(0, j + 1);
        // Odd rows use relative indices (-1 is the last vertex so far).
        auto ref = [&](size_t v) {
            std::string s = j % 2 ? std::to_string(int64_t(v) - int64_t(defined)) : std::to_string(v + 1);
            if (g.normals && g.texcoords) return s + "/" + s + "/" + s;
            if (g.normals) return s + "//" + s;
            if (g.texcoords) return s + "/" + s;
            return s;
        };
        for (int i = 0; i + 1 < g.w; ++i) {
            const size_t a = g.n(i, j - 1), b = g.n(i + 1, j - 1), c = g.n(i + 1, j), d = g.n(i, j);
            if (g.quad(i, j)) {
                const auto q = g.face({a, b, c, d});
                g.put("f " + ref(q[0]) + " " + ref(q[1]) + " " + ref(q[2]) + " " + ref(q[3]));
            } else {
                const auto t = g.face({a, b, c});
                g.put("f " + ref(t[0]) + " " + ref(t[1]) + " " + ref(t[2]));
                const auto u = g.face({a, c, d});
                g.put("f\t" + ref(u[0]) + "  " + ref(u[1]) + " " + ref(u[2]) + (i % 23 == 1 ? " # c" : ""));
            }
            if (g.short_faces && (i * 31 + j) % 97 == 0) {
                if (g.n_short++ == 0) g.first_short_line = g.line;
                g.put("f " + ref(a) + " " + ref(b));
            }
        }
    }
    for (int j = 0; j < g.h; ++j)  // the rows without colors get white
        for (int i = 0; i < g.w; ++i) {
            const auto c = g.colored(j) ? g.color(i, j) : std::array<float, 4>{1, 1, 1, 1};
            g.want.vertex_colors.insert(g.want.vertex_colors.end(), c.begin(), c.end());
        }
    return g;
}

// The line (1-based) holding byte `at` and the byte where it starts.
std::pair<size_t, size_t> line_at(const std::string& s, size_t at) {
    const size_t start = at == 0 ? 0 : s.rfind('\n', at - 1) + 1;
    return {size_t(1 + std::count(s.begin(), s.begin() + ptrdiff_t(start), '\n')), start};
}

// Line starts next to the cuts of every run count from 2 to 8: the first
// line of each run and the last line of the run before it.
std::set<size_t> starts_near_cuts(const std::string& s) {
    std::set<size_t> starts;
    for (size_t k = 2; k <= 8; ++k)
        for (size_t c = 1; c < k; ++c) {
            const size_t at = s.size() * c / k;
            const size_t next = s.find('\n', at == 0 ? 0 : at - 1);
            if (next == std::string::npos || next + 1 >= s.size()) continue;
            starts.insert(next + 1);
            starts.insert(line_at(s, next).second);
        }
    return starts;
}

// g's text (big enough to be cut into several runs) written to p and
// loaded: the arrays must be g.want and, with short faces, the warning must
// be "<p><where><count> face(s) with fewer than 3 vertices skipped".
void expect_grid_loads(const TextGrid& g, const fs::path& p, const std::string& where) {
    ASSERT_GT(g.text.size(), size_t(1) << 20) << "too small to be cut into several runs";
    std::ofstream(p, std::ios::binary) << g.text;
    std::unique_ptr<DataObject> obj;
    const auto warnings = warnings_of([&] { obj = load(p); });
    expect_same_arrays(parsed_arrays(*obj), g.want);
    if (g.n_short) {
        const std::string w = p.string() + where + std::to_string(g.n_short) + " face(s) with fewer than 3 vertices skipped";
        EXPECT_NE(std::find(warnings.begin(), warnings.end(), w), warnings.end()) << w;
    }
}

}  // namespace

TEST_F(FileIO, ObjParsedInRunsGivesTheArraysItWasBuiltFrom) {
    for (int variant = 0; variant < 4; ++variant) {
        TextGrid spec;
        spec.crlf = variant == 1;
        spec.normals = variant >= 2;
        spec.texcoords = variant == 3;
        spec.short_faces = variant == 1;
        SCOPED_TRACE("variant " + std::to_string(variant));
        const TextGrid g = grid_obj(spec);
        expect_grid_loads(g, tmp_ / "grid.obj", ":line " + std::to_string(g.first_short_line) + ": ");
    }
}

TEST_F(FileIO, ObjErrorsNameTheirLineWhereverTheRunsAreCut) {
    TextGrid spec;
    spec.w = 60, spec.h = 150;
    spec.normals = true;
    const TextGrid g = grid_obj(spec);
    auto error_of = [&](const std::string& text) { return load_message("bad.obj", text); };
    auto vertices_before = [&](size_t start) {  // counted independently: "v " at line starts
        size_t n = g.text.compare(0, 2, "v ") == 0;
        for (size_t p = g.text.find('\n'); p + 1 < start; p = g.text.find('\n', p + 1))
            n += g.text.compare(p + 1, 2, "v ") == 0 || g.text.compare(p + 1, 4, "  v ") == 0;
        return n;
    };
    size_t checked = 0;
    for (size_t start : starts_near_cuts(g.text)) {
        const size_t end = g.text.find('\n', start);
        const std::string old = g.text.substr(start, end - start);
        const size_t line = line_at(g.text, start).first;
        const std::string at = ":line " + std::to_string(line) + ": ";
        // A bad number or index where the line's first argument starts (same length, so the cuts stay).
        const size_t space = old.find_first_of(' ', old.find_first_not_of(' '));
        if (old.empty() || old[0] == '#' || old[0] == 'g' || space == std::string::npos) continue;
        const size_t arg = space + 1;
        std::string text = g.text;
        text[start + arg] = 'x';
        const std::string kind = old.rfind("f", 0) == 0 ? "invalid face index 'x" : "invalid number 'x";
        const std::string e1 = error_of(text);
        EXPECT_NE(e1.find(at + kind), std::string::npos) << e1 << " (want " << at << kind << ")";
        // The same line written as a face that reaches past the vertices defined so far.
        if (old.size() >= 24) {
            const size_t known = vertices_before(start);
            for (const std::string& idx : {std::to_string(known + 1), "-" + std::to_string(known + 1)}) {
                std::string face = "f 1 2 " + idx;
                face.resize(old.size(), ' ');
                text = g.text;
                text.replace(start, old.size(), face);
                const std::string want = at + "vertex index " + idx + " out of range (" + std::to_string(known) + " defined so far)";
                const std::string e2 = error_of(text);
                EXPECT_NE(e2.find(want), std::string::npos) << e2 << " (want " << want << ")";
            }
        }
        ++checked;
    }
    ASSERT_GT(g.text.size(), size_t(512) << 10) << "too small to be cut into several runs";
    EXPECT_GT(checked, size_t(20));
    // Two errors in different runs: the first in the file is reported.
    std::string two = g.text;
    const size_t late = two.find("\nv ", two.size() * 7 / 8) + 3, early = two.find("\nv ", two.size() / 8) + 3;
    two[late] = 'x';
    two[early] = 'x';
    EXPECT_NE(error_of(two).find(":line " + std::to_string(line_at(two, early).first) + ": invalid number"), std::string::npos)
        << error_of(two);
}

namespace {

// The grid as OFF: a header, one record per line (or, with wrap, some
// faces over two lines, which the reader takes front to back), colors on
// the second half's vertices and on every fifth face, comments and blank
// lines among the records.
TextGrid grid_off(TextGrid g, bool wrap) {
    std::vector<std::string> faces;
    std::vector<std::array<float, 4>> face_colors;
    g.want.face_offsets = {0};
    for (int j = 1; j < g.h; ++j)
        for (int i = 0; i + 1 < g.w; ++i) {
            const size_t a = g.n(i, j - 1), b = g.n(i + 1, j - 1), c = g.n(i + 1, j), d = g.n(i, j);
            auto add = [&](std::vector<size_t> corners) {
                const bool colored = g.want.n_faces() % 5 == 2;
                const auto f = g.face(std::move(corners));
                std::string s = std::to_string(f.size());
                for (size_t v : f) s += " " + std::to_string(v);
                if (colored) s += " " + fmt(0.5) + " " + fmt(0.25) + " 0 1";
                face_colors.push_back(colored ? std::array<float, 4>{0.5f, 0.25f, 0.0f, 1.0f} : std::array<float, 4>{1, 1, 1, 1});
                faces.push_back(s);
            };
            if (g.quad(i, j)) {
                add({a, b, c, d});
            } else {
                add({a, b, c});
                add({a, c, d});
            }
            if (g.short_faces && (i * 31 + j) % 97 == 0) {
                faces.push_back("2 " + std::to_string(a) + " " + std::to_string(b));
                ++g.n_short;
            }
        }
    g.put("COFF");
    g.put("# a grid");
    g.put(std::to_string(g.w * g.h) + " " + std::to_string(faces.size()) + " 0");
    g.body_at = g.text.size();
    for (int j = 0; j < g.h; ++j) {
        g.junk(j, false);
        for (int i = 0; i < g.w; ++i) {
            const auto p = g.point(i, j);
            g.want.points.insert(g.want.points.end(), p.begin(), p.end());
            std::string v = fmt(p[0]) + " " + fmt(p[1]) + " " + fmt(p[2]);
            const auto c = g.colored(j) ? g.color(i, j) : std::array<float, 4>{1, 1, 1, 1};
            if (g.colored(j)) v += " " + fmt(c[0]) + " " + fmt(c[1]) + " " + fmt(c[2]);
            g.want.vertex_colors.insert(g.want.vertex_colors.end(), c.begin(), c.end());
            g.put(v);
        }
    }
    g.faces_at = g.text.size();
    for (size_t f = 0; f < faces.size(); ++f) {
        if (f % 1000 == 10) g.put("# faces " + std::to_string(f));
        std::string s = faces[f];
        if (wrap && f % 501 == 7) s[s.find(' ')] = '\n';
        g.put(s);
    }
    for (const auto& c : face_colors) g.want.face_colors.insert(g.want.face_colors.end(), c.begin(), c.end());
    return g;
}

}  // namespace

TEST_F(FileIO, OffParsedInRunsGivesTheArraysItWasBuiltFrom) {
    for (int variant = 0; variant < 3; ++variant) {
        TextGrid spec;
        spec.crlf = variant == 1;
        spec.short_faces = variant == 1;
        SCOPED_TRACE("variant " + std::to_string(variant));
        const TextGrid g = grid_off(spec, variant == 2);  // 2: some records wrapped: read front to back
        expect_grid_loads(g, tmp_ / "grid.off", ": ");  // OFF's warning names no line
    }
}

TEST_F(FileIO, OffErrorsNameTheirLineWhereverTheRunsAreCut) {
    TextGrid spec;
    spec.w = 80, spec.h = 150;
    const TextGrid g = grid_off(spec, false);
    ASSERT_GT(g.text.size(), size_t(512) << 10) << "too small to be cut into several runs";
    const size_t nv = size_t(g.w * g.h);
    auto error_of = [&](const std::string& text) { return load_message("bad.off", text); };
    size_t checked = 0;
    for (size_t start : starts_near_cuts(g.text)) {
        const std::string old = g.text.substr(start, g.text.find('\n', start) - start);
        if (start < g.body_at || old.empty() || old[0] == '#') continue;
        const bool face = start >= g.faces_at;
        const std::string at = ":line " + std::to_string(line_at(g.text, start).first) + ": ";
        // A face's second index, or a vertex's first coordinate, made a letter.
        std::string text = g.text;
        text[start + (face ? old.find(' ', old.find(' ') + 1) + 1 : 0)] = 'x';
        const std::string want = at + (face ? "expected vertex index, found 'x" : "expected vertex coordinate, found 'x");
        const std::string e1 = error_of(text);
        EXPECT_NE(e1.find(want), std::string::npos) << e1 << " (want " << want << ")";
        std::string rec = "3 0 1 " + std::to_string(nv);  // an index past the vertices, in the same bytes
        if (face && old.size() >= rec.size()) {
            rec.resize(old.size(), ' ');
            text = g.text;
            text.replace(start, old.size(), rec);
            const std::string range = at + "vertex index " + std::to_string(nv) + " out of range";
            const std::string e2 = error_of(text);
            EXPECT_NE(e2.find(range), std::string::npos) << e2 << " (want " << range << ")";
        }
        ++checked;
    }
    EXPECT_GT(checked, size_t(20));
    // A header that promises one face more than the file holds.
    const size_t nf = g.want.n_faces();
    std::string more = g.text;
    const std::string counts = std::to_string(nv) + " " + std::to_string(nf) + " 0";
    ASSERT_EQ(more.compare(g.body_at - counts.size() - 1, counts.size(), counts), 0);
    more.replace(g.body_at - counts.size() - 1, counts.size(), std::to_string(nv) + " " + std::to_string(nf + 1) + " 0");
    EXPECT_NE(error_of(more).find("unexpected end of file, expected face vertex count"), std::string::npos) << error_of(more);
}

// The OBJ and OFF runs tell the mesh build whether every face is a
// triangle with three distinct vertices, as the binary PLY rows do. A
// triangle grid (several runs of lines) with one corner repeated, in each
// pair of positions and at faces spread over the runs, must lose that face
// in the build exactly as the same arrays built directly (which scan) do.
TEST_F(FileIO, TextRunsFindRepeatedCorners) {
    TextGrid spec;
    spec.quads = false;
    const size_t n = 2 * size_t(spec.w - 1) * size_t(spec.h - 1);
    const std::vector<std::pair<size_t, std::pair<int, int>>> cases = {
        {0, {1, 0}}, {n / 3, {2, 1}}, {n / 2, {0, 2}}, {n - 1, {2, 0}}, {size_t(-1), {0, 0}}};
    for (bool obj : {true, false})
        for (const auto& [face, pair] : cases) {
            SCOPED_TRACE(std::string(obj ? "obj" : "off") + " face " + std::to_string(face));
            TextGrid g = spec;
            g.edit = [face = face, to = pair.first, from = pair.second](size_t f, std::vector<size_t>& c) {
                if (f == face) c[size_t(to)] = c[size_t(from)];
            };
            g = obj ? grid_obj(g) : grid_off(g, false);
            ASSERT_EQ(g.want.n_faces(), n);
            ASSERT_GT(g.text.size(), size_t(1) << 20) << "too small to be cut into several runs";
            const fs::path p = tmp_ / (obj ? "runs.obj" : "runs.off");
            std::ofstream(p, std::ios::binary) << g.text;
            const MeshArrays loaded = arrays(*load(p)), direct = arrays(*build_mesh(g.want));
            EXPECT_EQ(loaded.n_faces(), face == size_t(-1) ? n : n - 1);
            EXPECT_EQ(loaded.face_indices, direct.face_indices);
            EXPECT_TRUE(loaded.points == direct.points);
        }
}

// A binary STL ribbon of n facets over n + 2 points, facet `bad` (if any)
// using one point twice; want: its welded arrays (points in first-seen order).
struct StlRibbon {
    std::string bytes;
    MeshArrays want;
};
StlRibbon stl_ribbon(size_t n, size_t bad = size_t(-1)) {
    StlRibbon r;
    for (size_t v = 0; v < n + 2; ++v) r.want.points.insert(r.want.points.end(), {double(v / 2), double(v % 2), 0.0});
    r.bytes.assign(80, ' ');
    const uint32_t count = uint32_t(n);
    r.bytes.append(reinterpret_cast<const char*>(&count), 4);
    r.want.face_offsets.push_back(0);
    for (size_t f = 0; f < n; ++f) {
        uint32_t c[3] = {uint32_t(f), uint32_t(f + 1), uint32_t(f + 2)};
        if (f % 2) std::swap(c[0], c[1]);  // a consistent orientation along the ribbon
        if (f == bad) c[2] = c[0];
        float facet[12] = {0, 0, 1};
        for (int k = 0; k < 3; ++k) {
            r.want.face_indices.push_back(c[k]);
            for (int j = 0; j < 3; ++j) facet[3 + 3 * k + j] = float(r.want.points[3 * c[k] + size_t(j)]);
        }
        r.want.face_offsets.push_back(uint32_t(3 * (f + 1)));
        r.bytes.append(reinterpret_cast<const char*>(facet), 48);
        r.bytes.append(2, '\0');
    }
    if (bad == n - 1) r.want.points.resize(3 * (n + 1));  // the last point was only in the last facet
    return r;
}

// The STL weld tells the mesh build the same (its indices are in range by
// construction). A ribbon of 200000 facets (several weld chunks) with one
// facet that uses a point twice, at facets spread over the chunks (44444
// spans a corner cut that is not a multiple of 3), must lose that facet in
// the build exactly as the welded arrays built directly do.
TEST_F(FileIO, StlWeldFindsRepeatedCorners) {
    constexpr size_t n = 200000;
    for (size_t bad : {size_t(0), size_t(44444), size_t(150001), n - 1, size_t(-1)}) {
        SCOPED_TRACE("facet " + std::to_string(bad));
        const StlRibbon r = stl_ribbon(n, bad);
        const fs::path p = tmp_ / "ribbon.stl";
        std::ofstream(p, std::ios::binary) << r.bytes;
        const auto obj = load(p);
        expect_same_arrays(parsed_arrays(*obj), r.want);
        const MeshArrays loaded = arrays(*obj), direct = arrays(*build_mesh(r.want));
        EXPECT_EQ(loaded.n_faces(), bad == size_t(-1) ? n : n - 1);
        EXPECT_EQ(loaded.face_indices, direct.face_indices);
        EXPECT_TRUE(loaded.points == direct.points);
    }
}

// Readers (and the STL weld's scratch) size their big arrays without
// zeroing them and get recycled blocks (recycled_blocks.h), dirty with an earlier load's data. Blocks
// filled with 0xAB, of every size these loads ask for, must not show
// through: what a load gives equals what its file says (a fresh mapping's
// zeros would hide an element a reader forgot, as face_offsets[0] once was).
TEST_F(FileIO, RecycledBlocksDoNotShowThroughLoads) {
    const auto dirty_blocks = [] {
        std::vector<std::pair<void*, size_t>> blocks;
        for (size_t mib : {2, 2, 4, 4, 6, 8, 10, 12, 16, 24}) {
            const size_t bytes = mib << 20;
            void* p = memory::recycled_blocks::take(bytes);
            std::memset(p, 0xAB, bytes);
            blocks.emplace_back(p, bytes);
        }
        for (auto [p, bytes] : blocks) memory::recycled_blocks::give_back(p, bytes);
    };
    TextGrid spec;
    spec.w = 300, spec.h = 300, spec.quads = false;  // 178,802 triangles: 2.1 MB of face indices
    for (bool obj : {true, false}) {
        SCOPED_TRACE(obj ? "obj" : "off");
        const TextGrid g = obj ? grid_obj(spec) : grid_off(spec, false);
        const fs::path p = tmp_ / (obj ? "dirty.obj" : "dirty.off");
        std::ofstream(p, std::ios::binary) << g.text;
        dirty_blocks();
        expect_same_arrays(parsed_arrays(*load(p)), g.want);
    }
    const StlRibbon stl = stl_ribbon(300000);  // 3.6 MB of face indices, 38 MB of weld scratch
    std::ofstream(tmp_ / "dirty.stl", std::ios::binary) << stl.bytes;
    dirty_blocks();
    expect_same_arrays(parsed_arrays(*load(tmp_ / "dirty.stl")), stl.want);
    GridPly ply;
    ply.w = 3;  // 264,000 faces: 3.2 MB of face indices
    std::ofstream(tmp_ / "dirty.ply", std::ios::binary) << ply.bytes();
    dirty_blocks();
    const MeshArrays a = parsed_arrays(*load(tmp_ / "dirty.ply"));
    ASSERT_EQ(a.n_faces(), ply.n_faces());
    size_t wrong = 0;
    for (size_t f = 0; f <= a.n_faces(); ++f) wrong += a.face_offsets[f] != 3 * f;
    for (uint32_t i : a.face_indices) wrong += i >= ply.n_vertices();
    for (size_t v = 0; v < ply.n_vertices(); ++v)
        for (int k = 0; k < 3; ++k) wrong += a.points[3 * v + size_t(k)] != ply.coordinate(v, k);
    EXPECT_EQ(wrong, 0u);
}

// An OM file (halfedge based) with a face that visits vertex 0 twice, a
// quad and a triangle written as one polygon 0 1 2 3 0 4 5: OpenMesh's
// low-level API builds it, its writer writes it. The reader keeps both.
TEST_F(FileIO, OmPolygonThatRepeatsAVertexIsSplit) {
    PolyMesh m;
    const double xy[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {-1, 0}, {-1, -1}};
    for (const auto& p : xy) m.add_vertex({p[0], p[1], 0});
    const int corners[7] = {0, 1, 2, 3, 0, 4, 5};
    std::vector<OpenMesh::HalfedgeHandle> inner, outer;
    for (int k = 0; k < 7; ++k) {
        const auto h = m.new_edge(OpenMesh::VertexHandle(corners[k]), OpenMesh::VertexHandle(corners[(k + 1) % 7]));
        inner.push_back(h);
        outer.push_back(m.opposite_halfedge_handle(h));
    }
    const auto f = m.new_face();
    m.set_halfedge_handle(f, inner[0]);
    for (int k = 0; k < 7; ++k) {
        m.set_face_handle(inner[size_t(k)], f);
        m.set_next_halfedge_handle(inner[size_t(k)], inner[size_t((k + 1) % 7)]);
        m.set_next_halfedge_handle(outer[size_t((k + 1) % 7)], outer[size_t(k)]);  // the boundary runs the other way
        m.set_halfedge_handle(OpenMesh::VertexHandle(corners[k]), outer[size_t((k + 6) % 7)]);  // outgoing, on the boundary
    }
    ASSERT_TRUE(OpenMesh::IO::write_mesh(m, (tmp_ / "repeat.om").string()));
    auto obj = load(tmp_ / "repeat.om");
    auto* poly = as_poly_mesh(obj.get());
    ASSERT_NE(poly, nullptr);
    EXPECT_EQ(poly->load_repairs(), (LoadRepairs{0, 0, 1}));
    const MeshArrays a = arrays(*obj);
    std::set<std::vector<uint32_t>> faces;  // each rotated to start at its smallest vertex
    for (size_t i = 0; i < a.n_faces(); ++i) {
        std::vector<uint32_t> v(a.face_indices.begin() + a.face_offsets[i], a.face_indices.begin() + a.face_offsets[i + 1]);
        std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
        faces.insert(v);
    }
    EXPECT_EQ(faces, (std::set<std::vector<uint32_t>>{{0, 1, 2, 3}, {0, 4, 5}}));
    EXPECT_EQ(a.n_vertices(), 6u);
}

// Writing to an extension whose writer does not take the object's type
// says which types each writable extension takes.
TEST_F(FileIO, RefusedWriteListsTheTypesOfEachExtension) {
    auto mesh = load(kData / "meshes" / "torus_quad.off");
    try {
        save(*mesh, tmp_ / "points.xyz");
        ADD_FAILURE() << "a PolyMesh written as .xyz";
    } catch (const InvalidInput& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("cannot write a PolyMesh as '.xyz'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("xyz (PointCloud)"), std::string::npos) << msg;
        EXPECT_NE(msg.find("ply (TriangleMesh, PolyMesh, PointCloud)"), std::string::npos) << msg;
        EXPECT_NE(msg.find("obj (TriangleMesh, PolyMesh)"), std::string::npos) << msg;
    }
    EXPECT_FALSE(fs::exists(tmp_ / "points.xyz"));
}

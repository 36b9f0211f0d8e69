// The lazy build of loaded meshes (pending_mesh.h, MeshObject): the built
// mesh equals one built at once, the file's point buffer becomes the
// mesh's own, and concurrent first uses build once. The faces' cleaning
// (face_clean.h) and what info() reports of a mesh object and its repairs.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/types/mesh_build.h"
#include "openflipper/types/mesh_object_info.h"

using namespace of;

namespace {

// A closed octahedron (manifold), plus a duplicate and a degenerate face when asked.
MeshArrays octahedron(bool degenerate = false) {
    MeshArrays a;
    a.points = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
    a.face_indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    if (degenerate) a.face_indices.insert(a.face_indices.end(), {0, 0, 1});
    for (uint32_t f = 0; f <= a.face_indices.size() / 3; ++f) a.face_offsets.push_back(3 * f);
    return a;
}

// Two tetrahedra sharing one vertex: the build splits it.
MeshArrays bowtie() {
    MeshArrays a;
    a.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
    a.face_indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6};
    for (uint32_t f = 0; f <= a.face_indices.size() / 3; ++f) a.face_offsets.push_back(3 * f);
    return a;
}

TriangleMeshObject& tri(std::unique_ptr<DataObject>& o) {
    auto* t = as_triangle_mesh(o.get());
    EXPECT_NE(t, nullptr);
    return *t;
}

void expect_same_mesh(const TriangleMeshObject& a, const TriangleMeshObject& b) {
    const MeshArrays x = to_arrays(a), y = to_arrays(b);
    EXPECT_EQ(x.points, y.points);
    EXPECT_EQ(x.face_offsets, y.face_offsets);
    EXPECT_EQ(x.face_indices, y.face_indices);
    EXPECT_EQ(x.vertex_normals, y.vertex_normals);
    EXPECT_EQ(a.mesh().n_edges(), b.mesh().n_edges());
}

}  // namespace

TEST(PendingMesh, AnswersCountsAndBoxWithoutBuilding) {
    auto o = make_pending_mesh(octahedron(true), false, "octa.off", "test");
    auto& m = tri(o);
    EXPECT_FALSE(m.is_built());
    EXPECT_EQ(m.n_faces(), 8u);  // the degenerate face is dropped, as the build drops it
    const BoundingBox b = m.bounding_box();
    EXPECT_TRUE(b.valid);
    EXPECT_EQ(b.min[0], -1.0);
    EXPECT_EQ(b.max[2], 1.0);
    const MeshArrays g = to_source_geometry(m);
    EXPECT_EQ(g.n_faces(), 8u);
    EXPECT_FALSE(m.is_built());
    EXPECT_EQ(m.mesh().n_faces(), 8u);  // mesh() builds
    EXPECT_TRUE(m.is_built());
    const MeshArrays built = to_source_geometry(m);
    EXPECT_EQ(built.points, g.points);
    EXPECT_EQ(built.face_indices, g.face_indices);
}

TEST(PendingMesh, BuildEqualsEagerBuildAndAdoptsThePoints) {
    MeshArrays a = octahedron();
    auto eager = build_triangle_mesh(a);
    auto o = make_pending_mesh(MeshArrays(a), false, "octa.off", "test");
    auto& m = tri(o);
    const double* file_points = nullptr;
    m.with_pending([&](PendingMesh& p) { file_points = p.arrays.points.data(); });
    ASSERT_NE(file_points, nullptr);
    expect_same_mesh(m, *eager);
    EXPECT_EQ(m.mesh().points()[0].data(), file_points);  // moved in, not copied
}

TEST(PendingMesh, NonManifoldInputSplitsOnBuild) {
    auto eager = build_triangle_mesh(bowtie());
    auto o = make_pending_mesh(bowtie(), false, "bowtie.off", "test");
    auto& m = tri(o);
    EXPECT_EQ(m.n_faces(), 8u);
    EXPECT_EQ(m.mesh().n_vertices(), 8u);  // the shared vertex split in two
    expect_same_mesh(m, *eager);
    // info's geometry maps the split back: the file's 7 vertices
    EXPECT_EQ(to_source_geometry(m).n_vertices(), 7u);
}

TEST(PendingMesh, ConcurrentFirstUsesBuildOnce) {
    auto o = make_pending_mesh(octahedron(), false, "octa.off", "test");
    auto& m = tri(o);
    std::vector<std::thread> threads;
    std::vector<const void*> seen(8);
    for (size_t i = 0; i < seen.size(); ++i)
        threads.emplace_back([&, i] { seen[i] = m.mesh().points(); });
    for (auto& t : threads) t.join();
    for (const void* p : seen) EXPECT_EQ(p, seen[0]);
    EXPECT_EQ(m.mesh().n_edges(), 12u);
}

TEST(PendingMesh, CloneAndSwapBuildFirst) {
    auto o = make_pending_mesh(octahedron(), false, "octa.off", "test");
    auto& m = tri(o);
    auto copy = m.clone();
    EXPECT_TRUE(m.is_built());
    expect_same_mesh(m, tri(copy));
    auto other = make_pending_mesh(bowtie(), false, "bowtie.off", "test");
    m.swap_data(*other);
    EXPECT_EQ(m.mesh().n_vertices(), 8u);
    EXPECT_EQ(tri(other).mesh().n_vertices(), 6u);
}

TEST(PendingMesh, AssignReplacesThePendingArrays) {
    auto o = make_pending_mesh(octahedron(), false, "octa.off", "test");
    auto& m = tri(o);
    auto b = build_triangle_mesh(bowtie());
    m.assign_data(*b);
    EXPECT_TRUE(m.is_built());
    EXPECT_EQ(m.n_faces(), 8u);
    EXPECT_EQ(m.mesh().n_vertices(), 8u);
}

TEST(PendingMesh, BadIndicesFailAtOnce) {
    MeshArrays a = octahedron();
    a.face_indices[4] = 99;
    EXPECT_THROW(make_pending_mesh(std::move(a), false, "bad.off", "test"), InvalidInput);
}

// scan_faces against what the arrays plainly are; the pending mesh's type
// follows its `triangles` (a triangle with a repeated vertex is still a
// triangle mesh, a quad makes a poly mesh).
TEST(PendingMesh, FaceFactsChooseTheMeshType) {
    MeshArrays clean = octahedron(), repeated = octahedron(true), quad = octahedron(), none;
    quad.face_indices.insert(quad.face_indices.end(), {0, 1, 2, 3});
    quad.face_offsets.push_back(uint32_t(quad.face_indices.size()));
    none.points = {0, 0, 0};
    EXPECT_EQ(scan_faces(clean), (FaceFacts{true, true, true}));
    EXPECT_EQ(scan_faces(repeated), (FaceFacts{true, false, true}));
    EXPECT_EQ(scan_faces(quad), (FaceFacts{true, false, false}));
    EXPECT_EQ(scan_faces(none), (FaceFacts{true, false, true}));
    MeshArrays far = octahedron();
    far.face_indices[5] = 6;
    EXPECT_FALSE(scan_faces(far).in_range);
    EXPECT_NE(as_triangle_mesh(make_pending_mesh(std::move(repeated), false, "r.off", "test").get()), nullptr);
    EXPECT_NE(as_poly_mesh(make_pending_mesh(std::move(quad), false, "q.off", "test").get()), nullptr);
}

namespace {

// The faces of a as vertex lists.
std::vector<std::vector<uint32_t>> face_lists(const CleanFaces& c) {
    std::vector<std::vector<uint32_t>> out;
    for (size_t f = 0; f < c.size(); ++f) out.emplace_back(c.corners + c.offsets[f], c.corners + c.offsets[f + 1]);
    return out;
}

MeshArrays one_polygon(size_t n_vertices, const std::vector<uint32_t>& corners) {
    MeshArrays a;
    a.points.assign(3 * n_vertices, 0.0);
    a.face_indices.assign(corners.begin(), corners.end());
    a.face_offsets = {0, uint32_t(corners.size())};
    return a;
}

}  // namespace

TEST(CleanFaces, PolygonsThatRepeatAVertexAreSplitThere) {
    // A quad and a triangle through vertex 0, written as one polygon.
    const MeshArrays a = one_polygon(6, {0, 1, 2, 3, 0, 4, 5});
    CleanFaces c;
    LoadRepairs r;
    clean_faces(a, scan_faces(a), false, &r, c);
    EXPECT_EQ(face_lists(c), (std::vector<std::vector<uint32_t>>{{0, 1, 2, 3}, {0, 4, 5}}));
    EXPECT_EQ(r, (LoadRepairs{0, 0, 1}));
    EXPECT_EQ(c.corner_source(0), 0u);  // vertex 0's corners: the first visit in the quad,
    EXPECT_EQ(c.corner_source(4), 4u);  // the second in the triangle (whose edge 0 -> 4 starts there)
    EXPECT_EQ(c.source(1), 0u);
    CleanFaces t;  // triangulated: the pieces' fans
    clean_faces(a, scan_faces(a), true, nullptr, t);
    EXPECT_EQ(face_lists(t), (std::vector<std::vector<uint32_t>>{{0, 1, 2}, {0, 2, 3}, {0, 4, 5}}));
}

TEST(CleanFaces, RepeatedLoopsAreKeptOnceAndSpikesDropped) {
    std::vector<uint32_t> quad_250;  // f 1 2 3 4 1 2 3 4 ... (1000 corners)
    for (int i = 0; i < 250; ++i) quad_250.insert(quad_250.end(), {0, 1, 2, 3});
    CleanFaces c;
    LoadRepairs r;
    const MeshArrays a = one_polygon(4, quad_250);
    clean_faces(a, scan_faces(a), false, &r, c);
    EXPECT_EQ(face_lists(c), (std::vector<std::vector<uint32_t>>{{0, 1, 2, 3}}));
    EXPECT_EQ(r.split_polygons, 1u);
    // A triangle with an edge walked out and back (2 -> 3 -> 2): the spike goes, the triangle stays.
    CleanFaces s;
    const MeshArrays b = one_polygon(4, {0, 1, 2, 3, 2});
    clean_faces(b, scan_faces(b), false, &r, s);
    EXPECT_EQ(face_lists(s), (std::vector<std::vector<uint32_t>>{{0, 1, 2}}));
    // Nothing but a spike: dropped.
    CleanFaces d;
    LoadRepairs rd;
    const MeshArrays e = one_polygon(2, {0, 1, 0, 1});
    clean_faces(e, scan_faces(e), false, &rd, d);
    EXPECT_EQ(d.size(), 0u);
    EXPECT_EQ(rd, (LoadRepairs{0, 1, 0}));
}

TEST(MeshObjectInfo, AgreesWithTheMeshBeforeAndAfterTheBuild) {
    auto o = make_pending_mesh(bowtie(), false, "bowtie.off", "test");
    auto& m = tri(o);
    const MeshInfo pending = mesh_object_info(m);  // only the build knows its splits: it builds
    EXPECT_TRUE(m.is_built());
    EXPECT_EQ(pending.vertices, m.mesh().n_vertices());
    EXPECT_EQ(pending.vertices, 8u);
    EXPECT_EQ(pending.components, 2u);  // the split vertex separates the tetrahedra
    EXPECT_EQ(pending.non_manifold_vertices, 1u);  // of the file: vertex 0
    EXPECT_EQ(pending.load_repairs, (LoadRepairs{1, 0, 0}));
    EXPECT_EQ(pending.genus, 0);

    auto clean = make_pending_mesh(octahedron(true), false, "octa.off", "test");
    auto& c = tri(clean);
    const MeshInfo kept = mesh_object_info(c);
    EXPECT_FALSE(c.is_built());  // the build keeps these arrays: answered from them
    EXPECT_EQ(kept.load_repairs, (LoadRepairs{0, 1, 0}));
    EXPECT_EQ(kept.vertices, c.mesh().n_vertices());
    const MeshInfo built = mesh_object_info(c);
    EXPECT_EQ(built.faces, kept.faces);
    EXPECT_EQ(built.edges, kept.edges);
    EXPECT_EQ(built.load_repairs, kept.load_repairs);
}

TEST(MeshInfo, MisorientedEdgesMakeTheirVerticesNonManifold) {
    MeshArrays a = octahedron();
    std::swap(a.face_indices[0], a.face_indices[1]);  // face 0 flipped: its three edges run as their neighbours'
    const MeshInfo i = compute_mesh_info(a);
    EXPECT_EQ(i.non_manifold_edges, 0u);
    EXPECT_EQ(i.non_manifold_vertices, 3u);
    EXPECT_FALSE(i.volume.has_value());
    EXPECT_EQ(compute_mesh_info(octahedron()).non_manifold_vertices, 0u);
}

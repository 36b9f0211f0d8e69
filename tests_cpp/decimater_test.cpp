// Decimater plug-in: our inline halfedge collapse (decimater/openmesh_inlined/collapse.h)
// against OpenMesh's own mesh.collapse(), halfedge for halfedge, on meshes
// with and without boundaries, through many random legal collapses.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <filesystem>
#include <random>

#include "decimater/openmesh_inlined/collapse.h"
#include "openflipper/types/mesh_traits.h"

namespace fs = std::filesystem;
using of::TriMesh;

namespace {

const fs::path kData = OF_DATA_DIR;

// Every connectivity link and deleted flag of a and b, equal.
void expect_same(const TriMesh& a, const TriMesh& b, size_t step) {
    ASSERT_EQ(a.n_vertices(), b.n_vertices());
    ASSERT_EQ(a.n_halfedges(), b.n_halfedges());
    for (auto v : a.vertices()) {
        ASSERT_EQ(a.halfedge_handle(v), b.halfedge_handle(v)) << "vertex " << v.idx() << " step " << step;
        ASSERT_EQ(a.status(v).deleted(), b.status(v).deleted()) << "vertex " << v.idx() << " step " << step;
    }
    for (auto h : a.halfedges()) {
        ASSERT_EQ(a.next_halfedge_handle(h), b.next_halfedge_handle(h)) << "halfedge " << h.idx() << " step " << step;
        ASSERT_EQ(a.prev_halfedge_handle(h), b.prev_halfedge_handle(h)) << "halfedge " << h.idx() << " step " << step;
        ASSERT_EQ(a.to_vertex_handle(h), b.to_vertex_handle(h)) << "halfedge " << h.idx() << " step " << step;
        ASSERT_EQ(a.face_handle(h), b.face_handle(h)) << "halfedge " << h.idx() << " step " << step;
        ASSERT_EQ(a.status(h).deleted(), b.status(h).deleted()) << "halfedge " << h.idx() << " step " << step;
    }
    for (auto e : a.edges()) ASSERT_EQ(a.status(e).deleted(), b.status(e).deleted()) << "edge " << e.idx();
    for (auto f : a.faces()) {
        ASSERT_EQ(a.halfedge_handle(f), b.halfedge_handle(f)) << "face " << f.idx() << " step " << step;
        ASSERT_EQ(a.status(f).deleted(), b.status(f).deleted()) << "face " << f.idx() << " step " << step;
    }
}

class Collapse : public ::testing::TestWithParam<const char*> {};

TEST_P(Collapse, SameAsOpenMesh) {
    TriMesh a;
    a.request_vertex_status(), a.request_edge_status(), a.request_halfedge_status(), a.request_face_status();
    ASSERT_TRUE(OpenMesh::IO::read_mesh(a, (kData / "meshes" / GetParam()).string()));
    TriMesh b = a;
    std::mt19937 rng(7);
    size_t done = 0, boundary = 0;
    // Collapse until a quarter of the vertices are gone; random halfedges,
    // OpenMesh's own legality test.
    const size_t goal = a.n_vertices() / 4;
    for (size_t tries = 0; done < goal && tries < 50 * goal; ++tries) {
        const TriMesh::HalfedgeHandle h(int(rng() % a.n_halfedges()));
        if (a.status(a.edge_handle(h)).deleted() || !a.is_collapse_ok(h)) continue;
        boundary += a.is_boundary(a.edge_handle(h)) || a.is_boundary(a.from_vertex_handle(h));
        a.collapse(h);
        of::decimation::collapse_halfedge(b, h);
        if (++done % 500 == 0) expect_same(a, b, done);
        if (HasFatalFailure()) return;
    }
    EXPECT_EQ(done, goal);
    expect_same(a, b, done);
    if (std::string(GetParam()) == "mesh_with_border.off") {
        EXPECT_GT(boundary, 10u);
    }
    a.garbage_collection(), b.garbage_collection();
    expect_same(a, b, done);
}

INSTANTIATE_TEST_SUITE_P(Meshes, Collapse, ::testing::Values("bunny.off", "mesh_with_border.off", "3holes.off"));

}  // namespace

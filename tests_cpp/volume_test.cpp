// Volume meshes (cpp/types/volume): topology builds, reference cells,
// measures, boundary, info and encoding, on hand-built meshes whose
// numbers are known: the unit cube split into 5 and into 6 tets, and a
// 2x2x2 grid of hexes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "openflipper/core/errors.h"
#include "openflipper/types/mesh_info.h"
#include "openflipper/types/volume/cell_geometry.h"
#include "openflipper/types/volume/cell_orientation.h"
#include "openflipper/types/volume/volume_boundary.h"
#include "openflipper/types/volume/volume_encode.h"
#include "openflipper/types/volume/volume_info.h"
#include "openflipper/types/volume/volume_view.h"

using namespace of;
using namespace of::volume;

namespace {

// Cube corner v = x + 2 y + 4 z.
PointArray cube_points(double size = 1) {
    PointArray p;
    for (int v = 0; v < 8; ++v) p.insert(p.end(), {size * (v & 1), size * ((v >> 1) & 1), size * ((v >> 2) & 1)});
    return p;
}

double det3(const PointArray& P, std::array<int32_t, 4> t) {
    const double* a = &P[3 * size_t(t[0])];
    double u[3][3];
    for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) u[k][c] = P[3 * size_t(t[size_t(k) + 1]) + size_t(c)] - a[c];
    return u[0][0] * (u[1][1] * u[2][2] - u[1][2] * u[2][1]) - u[0][1] * (u[1][0] * u[2][2] - u[1][2] * u[2][0]) +
           u[0][2] * (u[1][0] * u[2][1] - u[1][1] * u[2][0]);
}

// Tets given positively oriented by an independent determinant.
std::unique_ptr<VolumeMeshObject> tets(PointArray P, std::vector<std::array<int32_t, 4>> cells) {
    CellVertices cv;
    cv.shape = CellType::Tetrahedron;
    for (auto t : cells) {
        if (det3(P, t) < 0) std::swap(t[2], t[3]);
        cv.vertices.insert(cv.vertices.end(), t.begin(), t.end());
    }
    return make_volume_mesh(std::move(P), std::move(cv));
}

std::unique_ptr<VolumeMeshObject> cube5() {
    return tets(cube_points(), {{0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}, {1, 2, 4, 7}});
}
std::unique_ptr<VolumeMeshObject> cube6() {
    return tets(cube_points(), {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}});
}

// The n x n x n grid of hexes over [0, 1]^3.
std::unique_ptr<VolumeMeshObject> hex_grid(int n) {
    PointArray P;
    const auto id = [&](int i, int j, int k) { return int32_t(i + (n + 1) * (j + (n + 1) * k)); };
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) P.insert(P.end(), {double(i) / n, double(j) / n, double(k) / n});
    CellVertices cv;
    cv.shape = CellType::Hexahedron;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                cv.vertices.insert(cv.vertices.end(), {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                                       id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
    return make_volume_mesh(std::move(P), std::move(cv));
}

}  // namespace

TEST(VolumeTopology, CubeOfFiveTets) {
    auto vm = cube5();
    EXPECT_EQ(vm->type_name(), "TetrahedralMesh");
    EXPECT_FALSE(vm->faces_built());
    const VolumeInfo i = compute_volume_info(*vm);
    EXPECT_EQ(i.vertices, 8u);
    EXPECT_EQ(i.cells, 5u);
    EXPECT_EQ(i.faces, 16u);   // 12 boundary triangles + the central tet's 4 faces
    EXPECT_EQ(i.edges, 18u);   // 12 cube edges + 6 face diagonals
    EXPECT_EQ(i.boundary_faces, 12u);
    EXPECT_NEAR(i.volume, 1.0, 1e-14);
    EXPECT_NEAR(i.boundary_area, 6.0, 1e-14);
    EXPECT_TRUE(i.boundary_closed);
    EXPECT_TRUE(i.manifold);
    EXPECT_EQ(i.components, 1u);
    EXPECT_EQ(i.boundary_components, 1u);
    EXPECT_EQ(i.inverted_cells, 0u);
    EXPECT_EQ(i.orientation_conflicts, 0u);
    // Euler characteristic of a ball: V - E + F - C = 1.
    EXPECT_EQ(int(i.vertices) - int(i.edges) + int(i.faces) - int(i.cells), 1);
    const std::vector<double> v = cell_volumes(*vm);
    for (size_t c = 0; c < 4; ++c) EXPECT_NEAR(v[c], 1.0 / 6, 1e-15);
    EXPECT_NEAR(v[4], 1.0 / 3, 1e-15);
    // The central tet is regular: radius ratio 1, dihedral angles acos(1/3).
    EXPECT_NEAR(cell_quality(*vm, Quality::RadiusRatio)[4], 1.0, 1e-12);
    EXPECT_NEAR(cell_quality(*vm, Quality::MinDihedral)[4], std::acos(1.0 / 3) * 180 / std::numbers::pi, 1e-10);
    // A corner tet: right angles at the corner, the smallest dihedral angle acos(1/sqrt(3)).
    EXPECT_NEAR(cell_quality(*vm, Quality::MinDihedral)[0], std::acos(1 / std::sqrt(3.0)) * 180 / std::numbers::pi, 1e-10);
}

TEST(VolumeTopology, CubeOfSixTets) {
    auto vm = cube6();
    const VolumeInfo i = compute_volume_info(*vm);
    EXPECT_EQ(i.faces, 18u);  // 12 boundary + 6 through the diagonal 0-7
    EXPECT_EQ(i.edges, 19u);  // 12 + 6 face diagonals + the space diagonal
    EXPECT_EQ(i.boundary_faces, 12u);
    EXPECT_NEAR(i.volume, 1.0, 1e-14);
    EXPECT_NEAR(i.boundary_area, 6.0, 1e-14);
    EXPECT_TRUE(i.manifold);
    for (double x : cell_volumes(*vm)) EXPECT_NEAR(x, 1.0 / 6, 1e-15);
    // The space diagonal is an edge of all six tets: its faces are the six interior ones.
    const auto edges = vm->edges();
    const auto adj = vm->adjacency();
    bool found = false;
    for (size_t e = 0; e < edges->n_edges(); ++e) {
        const auto [a, b] = std::minmax(edges->edges[2 * e], edges->edges[2 * e + 1]);
        if (a != 0 || b != 7) continue;
        found = true;
        EXPECT_EQ(adj->edge_face_offsets[e + 1] - adj->edge_face_offsets[e], 6);
    }
    EXPECT_TRUE(found);
    EXPECT_EQ(adj->vertex_cell_offsets[1] - adj->vertex_cell_offsets[0], 6);  // vertex 0 is in every tet
    EXPECT_EQ(adj->vertex_cell_offsets[2] - adj->vertex_cell_offsets[1], 2);  // vertex 1 in two
}

TEST(VolumeTopology, HexGrid) {
    auto vm = hex_grid(2);
    EXPECT_EQ(vm->type_name(), "HexahedralMesh");
    const VolumeInfo i = compute_volume_info(*vm);
    EXPECT_EQ(i.vertices, 27u);
    EXPECT_EQ(i.cells, 8u);
    EXPECT_EQ(i.faces, 36u);
    EXPECT_EQ(i.edges, 54u);
    EXPECT_EQ(i.boundary_faces, 24u);
    EXPECT_NEAR(i.volume, 1.0, 1e-14);
    EXPECT_NEAR(i.boundary_area, 6.0, 1e-14);
    EXPECT_TRUE(i.manifold);
    EXPECT_NEAR(i.min_quality, 1.0, 1e-14);  // scaled Jacobian of cubes
    for (double x : cell_volumes(*vm)) EXPECT_NEAR(x, 0.125, 1e-15);
}

TEST(VolumeTopology, FacesPointIntoTheirCellsAndTheBoundaryOut) {
    auto vm = hex_grid(3);
    const auto f = vm->faces();
    const double* P = vm->points().data();
    const std::vector<double> centroids = cell_centroids(*vm);
    for (size_t c = 0; c < f->n_cells(); ++c)
        for (int32_t h : f->cell(c)) {
            // Newell normal of the half-face against the direction to the cell centroid.
            double n[3] = {0, 0, 0}, m[3] = {0, 0, 0};
            const size_t k = f->face_size(size_t(h >> 1));
            for (size_t i = 0; i < k; ++i) {
                const double* a = P + 3 * size_t(f->halfface_vertex(h, i));
                const double* b = P + 3 * size_t(f->halfface_vertex(h, (i + 1) % k));
                n[0] += (a[1] - b[1]) * (a[2] + b[2]), n[1] += (a[2] - b[2]) * (a[0] + b[0]), n[2] += (a[0] - b[0]) * (a[1] + b[1]);
                for (int d = 0; d < 3; ++d) m[d] += a[d] / double(k);
            }
            double dot = 0;
            for (int d = 0; d < 3; ++d) dot += n[d] * (centroids[3 * c + size_t(d)] - m[d]);
            EXPECT_GT(dot, 0) << "cell " << c << " half-face " << h;
        }
    const BoundarySurface s = extract_boundary(*vm);
    const MeshInfo si = compute_mesh_info(s.arrays);
    ASSERT_TRUE(si.volume.has_value());
    EXPECT_NEAR(*si.volume, 1.0, 1e-12);  // positive: the surface's normals point out
    EXPECT_EQ(si.boundary_loops, 0u);
    EXPECT_EQ(si.non_manifold_edges, 0u);
    EXPECT_EQ(s.vertex_map.size(), 56u);  // the 4^3 grid vertices but the 2^3 inside
    for (size_t v = 0; v < s.vertex_map.size(); ++v)
        for (int d = 0; d < 3; ++d) EXPECT_EQ(s.arrays.points[3 * v + size_t(d)], P[3 * size_t(s.vertex_map[v]) + size_t(d)]);
}

TEST(VolumeTopology, NumberingDoesNotDependOnTheThreadCount) {
    auto big = hex_grid(24);
    std::shared_ptr<const Faces> parallel = big->faces();
    std::shared_ptr<const Edges> parallel_edges = big->edges();
    Faces serial;
    Edges serial_edges;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        serial = faces_from_cells(*big->cell_vertices(), big->n_vertices());
        serial_edges = edges_from_faces(serial, big->n_vertices());
    }
    EXPECT_EQ(serial.face_offsets, parallel->face_offsets);
    EXPECT_EQ(serial.face_vertices, parallel->face_vertices);
    EXPECT_EQ(serial.cell_halffaces, parallel->cell_halffaces);
    EXPECT_EQ(serial.halfface_cell, parallel->halfface_cell);
    EXPECT_EQ(serial_edges.edges, parallel_edges->edges);
    EXPECT_EQ(serial_edges.face_halfedges, parallel_edges->face_halfedges);
}

TEST(CellShapes, TuplesComeBackFromTheirFacesInAnyFaceOrder) {
    std::mt19937 rng(7);
    for (const CellShapeInfo* s : {&tetrahedron(), &hexahedron()}) {
        std::vector<int32_t> tuple(s->n_vertices);
        std::iota(tuple.begin(), tuple.end(), 100);
        std::vector<std::array<int32_t, 4>> loops(s->n_faces);
        for (size_t k = 0; k < s->n_faces; ++k)
            for (size_t i = 0; i < s->face_size[k]; ++i) loops[k][i] = tuple[s->faces[k][i]];
        // The shape's own face order gives the tuple back exactly.
        if (s == &tetrahedron()) {
            std::array<int32_t, 4> t;
            ASSERT_TRUE(tet_from_faces(std::span<const std::array<int32_t, 4>, 4>(loops.data(), 4), t));
            EXPECT_TRUE(std::equal(t.begin(), t.end(), tuple.begin()));
        } else {
            std::array<int32_t, 8> h;
            ASSERT_TRUE(hex_from_faces(std::span<const std::array<int32_t, 4>, 6>(loops.data(), 6), h));
            EXPECT_TRUE(std::equal(h.begin(), h.end(), tuple.begin()));
        }
        // Shuffled faces and rotated loops still give a tuple with the same faces and orientation.
        for (int trial = 0; trial < 20; ++trial) {
            auto shuffled = loops;
            std::shuffle(shuffled.begin(), shuffled.end(), rng);
            for (size_t k = 0; k < s->n_faces; ++k) std::rotate(shuffled[k].begin(), shuffled[k].begin() + trial % s->face_size[k], shuffled[k].begin() + s->face_size[k]);
            std::vector<int32_t> got;
            if (s == &tetrahedron()) {
                std::array<int32_t, 4> t;
                ASSERT_TRUE(tet_from_faces(std::span<const std::array<int32_t, 4>, 4>(shuffled.data(), 4), t));
                got.assign(t.begin(), t.end());
            } else {
                std::array<int32_t, 8> h;
                ASSERT_TRUE(hex_from_faces(std::span<const std::array<int32_t, 4>, 6>(shuffled.data(), 6), h));
                got.assign(h.begin(), h.end());
            }
            // Same faces (as rotated loops) as the original tuple's.
            for (size_t k = 0; k < s->n_faces; ++k) {
                std::vector<int32_t> want(s->face_size[k]);
                for (size_t i = 0; i < want.size(); ++i) want[i] = got[s->faces[k][i]];
                bool matched = false;
                for (const auto& l : loops)
                    for (size_t r = 0; r < want.size() && !matched; ++r) {
                        bool same = true;
                        for (size_t i = 0; i < want.size(); ++i) same &= l[(i + r) % want.size()] == want[i];
                        matched = same;
                    }
                EXPECT_TRUE(matched) << s->name << " trial " << trial << " face " << k;
            }
        }
    }
    // A face the other way round (a neighbour's view) still gives the tuple back; faces that are no tet do not.
    std::vector<std::array<int32_t, 4>> turned = {{0, 1, 2, 0}, {0, 2, 3, 0}, {0, 3, 1, 0}, {1, 2, 3, 0}};
    std::array<int32_t, 4> t;
    ASSERT_TRUE(tet_from_faces(std::span<const std::array<int32_t, 4>, 4>(turned.data(), 4), t));
    EXPECT_EQ(t, (std::array<int32_t, 4>{0, 1, 2, 3}));
    std::vector<std::array<int32_t, 4>> twice = {{0, 1, 2, 0}, {0, 2, 3, 0}, {0, 3, 1, 0}, {0, 1, 2, 0}};
    EXPECT_FALSE(tet_from_faces(std::span<const std::array<int32_t, 4>, 4>(twice.data(), 4), t));
}

TEST(VolumeMesh, CheckedSpecializationsRefuseOtherCells) {
    TetrahedralMeshObject tet;
    tet.points() = cube_points();
    CellVertices hexes;
    hexes.shape = CellType::Hexahedron;
    hexes.vertices = {0, 1, 3, 2, 4, 5, 7, 6};
    EXPECT_THROW(tet.set_cells(hexes), InvalidInput);
    CellVertices bad;
    bad.shape = CellType::Tetrahedron;
    bad.vertices = {0, 1, 2, 8};  // vertex 8 does not exist
    try {
        tet.set_cells(bad);
        FAIL();
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("cell 0 uses vertex 8"), std::string::npos) << e.what();
    }
}

TEST(VolumeMesh, InvertedTetsAreReportedNotRefused) {
    auto vm = cube5();
    CellVertices cv = *vm->cell_vertices();
    std::swap(cv.vertices[0], cv.vertices[1]);  // turn cell 0 inside out
    vm->set_cells(cv);
    const VolumeInfo i = compute_volume_info(*vm);
    EXPECT_EQ(i.inverted_cells, 1u);
    EXPECT_NEAR(cell_volumes(*vm)[0], -1.0 / 6, 1e-15);
    EXPECT_LT(cell_quality(*vm, Quality::RadiusRatio)[0], 0);
    EXPECT_EQ(i.orientation_conflicts, 1u);  // it meets the central tet with the same orientation
    EXPECT_EQ(i.boundary_faces, 12u);        // faces still pair up
}

TEST(VolumeMesh, ScaledJacobianOfAShearedHex) {
    PointArray P;
    const double s = 0.75;  // x += s * y
    for (int v = 0; v < 8; ++v) {
        const double x = v & 1, y = (v >> 1) & 1, z = (v >> 2) & 1;
        P.insert(P.end(), {x + s * y, y, z});
    }
    CellVertices cv;
    cv.shape = CellType::Hexahedron;
    cv.vertices = {0, 1, 3, 2, 4, 5, 7, 6};
    auto vm = make_volume_mesh(std::move(P), std::move(cv));
    EXPECT_NEAR(cell_quality(*vm, Quality::ScaledJacobian)[0], 1 / std::sqrt(1 + s * s), 1e-14);
    EXPECT_NEAR(cell_volumes(*vm)[0], 1.0, 1e-14);  // shear keeps the volume
}

TEST(VolumeMesh, PolyhedraFromFacesAndTheirOrientationRepair) {
    // The unit cube as one polyhedron, faces listed outward (as cinolib writes them), then repaired.
    PointArray P = cube_points();
    IndexArray fo{0, 4, 8, 12, 16, 20, 24};
    IndexArray fv{0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
    IndexArray co{0, 6}, ch{0, 2, 4, 6, 8, 10};
    // Consistent on its own: kept (and reported inverted); with faces that disagree it is repaired.
    EXPECT_EQ(orient_cells(fo, fv, co, ch, P.data()), 0u);
    ch[0] ^= 1, ch[3] ^= 1;
    EXPECT_EQ(orient_cells(fo, fv, co, ch, P.data()), 1u);
    for (int32_t h : ch) EXPECT_EQ(h & 1, 1);  // every face reversed: now into the cell
    auto faces = std::make_shared<const Faces>(faces_from_loops(fo, fv, co, ch, 8));
    auto vm = make_volume_mesh(std::move(P), faces, nullptr);
    EXPECT_EQ(vm->type_name(), "HexahedralMesh");  // six closing quads make a hex
    EXPECT_NEAR(cell_volumes(*vm)[0], 1.0, 1e-14);
    // A cell whose faces do not close is refused, naming it.
    IndexArray ch_open{1, 3, 5, 7, 9};
    IndexArray co_open{0, 5};
    EXPECT_THROW(faces_from_loops(fo, fv, co_open, ch_open, 8), InvalidInput);
}

TEST(VolumeMesh, CutPlaneClassifiesCells) {
    auto vm = hex_grid(2);
    const CutPlane plane{{0.5, 0, 0}, {1, 0, 0}};
    vm->set_cut_plane(&plane);
    const auto sides = classify_cells(*vm);
    // Cells in x < 0.5 touch the plane (kept), cells in x > 0.5 lie in front of it (removed).
    EXPECT_EQ(std::count(sides.begin(), sides.end(), CutSide::Kept), 4);
    EXPECT_EQ(std::count(sides.begin(), sides.end(), CutSide::Removed), 4);
    const CutPlane through{{0.25, 0, 0}, {1, 0, 0}};
    vm->set_cut_plane(&through);
    const auto s2 = classify_cells(*vm);
    EXPECT_EQ(std::count(s2.begin(), s2.end(), CutSide::Cut), 4);
    EXPECT_EQ(std::count(s2.begin(), s2.end(), CutSide::Removed), 4);
    const CutPlane zero{{0, 0, 0}, {0, 0, 0}};
    EXPECT_THROW(vm->set_cut_plane(&zero), InvalidInput);
}

TEST(VolumeMesh, EncodeDecodeRoundTrips) {
    auto vm = hex_grid(2);
    vm->properties().add(Entity::Cell, "ref", DType::Int32, 1, vm->n_cells()).as<int32_t>()[3] = 7;
    vm->properties().add(Entity::Vertex, "t", DType::Float64, 3, vm->n_vertices()).as<double>()[5] = 0.25;
    vm->group_names().push_back({3, 7, "seven"});
    vm->selection_data(Entity::Cell)[2] = 1;
    const CutPlane plane{{0.1, 0.2, 0.3}, {0, 1, 0}};
    vm->set_cut_plane(&plane);
    color_cells(*vm, cell_volumes(*vm), "volume");
    const EncodedObject e = encode_volume_mesh(*vm);
    auto back = decode_volume_mesh(e);
    auto* vb = as_volume_mesh(back.get());
    ASSERT_NE(vb, nullptr);
    EXPECT_EQ(vb->type_name(), "HexahedralMesh");
    EXPECT_EQ(vb->points(), vm->points());
    EXPECT_EQ(vb->cell_vertices()->vertices, vm->cell_vertices()->vertices);
    EXPECT_TRUE(vb->properties() == vm->properties());
    EXPECT_EQ(vb->group_names(), vm->group_names());
    ASSERT_NE(vb->cut_plane(), nullptr);
    EXPECT_EQ(*vb->cut_plane(), plane);
    EXPECT_EQ(vb->cell_colors(), vm->cell_colors());
    EXPECT_EQ(vb->selection_data(Entity::Cell)[2], 1);
    EXPECT_EQ(encode_volume_mesh(*vb).arrays, e.arrays);
}

TEST(VolumeMesh, UndoPartsKeepOnlyTheViewState) {
    auto vm = hex_grid(2);
    auto part = vm->save_part(UpdateType::Visibility);
    ASSERT_NE(part, nullptr);
    const CutPlane plane{{0.5, 0.5, 0.5}, {0, 0, 1}};
    vm->set_cut_plane(&plane);
    vm->swap_part(*part);  // undo: back to no cut
    EXPECT_EQ(vm->cut_plane(), nullptr);
    vm->swap_part(*part);  // redo
    ASSERT_NE(vm->cut_plane(), nullptr);
    EXPECT_EQ(vm->save_part(UpdateType::Geometry), nullptr);  // geometry changes copy the whole mesh
    // A clone shares the built topology (immutable) and copies the rest.
    auto faces = vm->faces();
    auto copy = vm->clone();
    EXPECT_EQ(as_volume_mesh(copy.get())->faces(), faces);
    as_volume_mesh(copy.get())->points()[0] = 42;
    EXPECT_EQ(vm->points()[0], 0);
}

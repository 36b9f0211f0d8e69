#include "openflipper/render/mesh_gpu.h"

#include <meshoptimizer.h>

#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include "openflipper/core/errors.h"
#include "openflipper/render/index_order.h"
#include "openflipper/render/seam_split.h"
#include "openflipper/scenegraph/object_node.h"
#include "openflipper/types/mesh_object.h"

namespace of {

namespace {

struct MeshGpuState : GpuBuilderState {
    std::vector<uint32_t> tris;  // triangle corners in the uploaded order (cache order, then overdraw order once reorder is taken in)
    SeamSplit seams;             // meshes with halfedge texcoords
    std::vector<uint32_t> selected_elements;  // the selected edges' pairs, then vertices, last uploaded
    // The overdraw step of tris running on a detached thread (b.background): its own copies of the
    // triangles and positions, so a later topology change just drops it.
    std::future<IndexOrder> reorder;
    bool background_done() const override {
        return reorder.valid() && reorder.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    }
    void wait_background() const override {
        if (reorder.valid()) reorder.wait();
    }
};

// Every triangle of mesh in face order (polygons as fans from their first halfedge): f(face, h0, h1, h2).
template <class Mesh, class F>
void for_each_fan_triangle(const Mesh& mesh, F&& f) {
    for (auto fh : mesh.faces()) {
        auto h0 = mesh.halfedge_handle(fh);
        auto h = mesh.next_halfedge_handle(h0);
        for (auto hn = mesh.next_halfedge_handle(h); hn != h0; h = hn, hn = mesh.next_halfedge_handle(hn)) f(fh, h0, h, hn);
    }
}

// The optimized order replaces st.tris; the drawn triangle -> face map follows it.
void take_order(IndexOrder&& r, MeshGpuState& st, std::vector<uint32_t>& tri_face, IndexStats& stats) {
    std::vector<uint32_t> faces(r.source.size());
    for (size_t t = 0; t < faces.size(); ++t) faces[t] = tri_face[r.source[t]];
    tri_face.swap(faces);
    st.tris.swap(r.triangles);
    stats.acmr_after = r.acmr;
}

uint32_t pack(const OpenMesh::Vec4f& c) { return pack_rgba8(c[0], c[1], c[2], c[3]); }

// Texcoords per halfedge only (vertex texcoords win when a mesh has both).
template <class Mesh>
bool has_corner_texcoords(const Mesh& mesh) {
    return mesh.has_halfedge_texcoords2D() && !mesh.has_vertex_texcoords2D();
}

// Builds/updates the buffers of a mesh; b's stale parts as widened by the caller.
template <class MO>
void update_mesh(GpuBuild& b, MeshGpuState& st, const MO& obj) {
    GpuGeometry& g = b.geometry;
    std::vector<uint32_t>& tris = st.tris;
    std::vector<uint32_t>& tri_face = b.triangle_primitive;
    SeamSplit& seams = st.seams;
    const bool topo = b.topology, geom = b.geometry_changed, optimize = b.optimize;
    const auto& mesh = obj.mesh();
    // Background optimization done: its order is drawn from now on, with the per-triangle data in it.
    bool reordered = false;
    if (!topo && st.background_done()) {
        try {
            take_order(st.reorder.get(), st, tri_face, b.stats);
            reordered = true;
        } catch (const std::exception& e) {  // the unoptimized order stays: a valid picture
            warn_once("gpu reorder", std::string("index optimization failed, drawing the unoptimized order: ") + e.what());
        }
    }
    const bool sel = b.selection || reordered, color = b.color || reordered;
    const size_t n_mesh_vertices = mesh.n_vertices();
    const bool corner_uv = has_corner_texcoords(mesh);
    // Float positions per render vertex, made once per update: the index
    // optimizer and the geometry upload both read them (after the seams are known).
    std::vector<float> pos;
    auto positions = [&]() -> const std::vector<float>& {
        if (pos.empty()) {
            pos.resize(n_mesh_vertices * 3);
            for (auto v : mesh.vertices())
                for (int k = 0; k < 3; ++k) pos[size_t(v.idx()) * 3 + k] = float(mesh.point(v)[k]);
            seams.extend(pos, 3);
        }
        return pos;
    };
    if (topo) {
        st.reorder = {};  // an optimization of the old triangles is dropped (its thread ends on its own)
        tris.clear();
        tri_face.clear();
        tris.reserve(mesh.n_faces() * 3);
        tri_face.reserve(mesh.n_faces());
        std::vector<float> uv;  // per corner, with corner_uv
        auto corner = [&](auto h) {
            tris.push_back(uint32_t(mesh.to_vertex_handle(h).idx()));
            if (corner_uv) uv.insert(uv.end(), mesh.texcoord2D(h).data(), mesh.texcoord2D(h).data() + 2);
        };
        for_each_fan_triangle(mesh, [&](auto f, auto h0, auto h1, auto h2) {
            corner(h0), corner(h1), corner(h2);
            tri_face.push_back(uint32_t(f.idx()));
        });
        seams = corner_uv ? split_seams(tris, uv, n_mesh_vertices) : SeamSplit{};
        const size_t nv = seams.render_vertices(n_mesh_vertices);  // more than the mesh's at texture seams
        b.stats.acmr_before = b.stats.acmr_after = tris.empty() ? 0 : meshopt_analyzeVertexCache(tris.data(), tris.size(), nv, 32, 0, 0).acmr;
        if (optimize && !tris.empty() && nv > 0) {
            if (b.background) {
                take_order(cache_order(tris, nv), st, tri_face, b.stats);
                std::packaged_task<IndexOrder()> task([t = tris, p = positions(), nv] { return overdraw_order(t, p, nv); });
                st.reorder = task.get_future();
                std::thread(std::move(task)).detach();
            } else {
                take_order(full_order(tris, positions(), nv), st, tri_face, b.stats);
            }
        }
        b.upload(g.triangles, tris);
        g.n_triangle_indices = uint32_t(tris.size());
        g.n_edge_indices = uint32_t(mesh.n_edges() * 2);
        g.n_vertices = uint32_t(n_mesh_vertices);  // points and edges: the mesh's own vertices
    }
    if (reordered) b.upload(g.triangles, tris);
    if (topo || sel) {
        // The edge index buffer: every edge, then the selected edges' pairs ("selected_edges") and the
        // selected vertices ("selected_vertices", drawn as points), rebuilt when the selection changes.
        // Only a change of those is uploaded (a face selection change uploads the face bits alone).
        auto& o = const_cast<MO&>(obj);
        const uint8_t* es = o.edge_selection_data();
        const uint8_t* vs = o.vertex_selection_data();
        std::vector<uint32_t> selected;
        for (size_t e = 0; es && e < mesh.n_edges(); ++e)
            if (es[e]) {
                auto h = mesh.halfedge_handle(typename MO::Mesh::EdgeHandle(int(e)), 0);
                selected.insert(selected.end(), {uint32_t(mesh.from_vertex_handle(h).idx()), uint32_t(mesh.to_vertex_handle(h).idx())});
            }
        const uint32_t n_selected_edge_indices = uint32_t(selected.size());
        for (size_t v = 0; vs && v < n_mesh_vertices; ++v)
            if (vs[v]) selected.push_back(uint32_t(v));
        if (topo || selected != st.selected_elements) {
            std::vector<uint32_t> edges;
            edges.reserve(mesh.n_edges() * 2 + selected.size());
            for (auto e : mesh.edges()) {
                auto h = mesh.halfedge_handle(e, 0);
                edges.push_back(uint32_t(mesh.from_vertex_handle(h).idx()));
                edges.push_back(uint32_t(mesh.to_vertex_handle(h).idx()));
            }
            const uint32_t n_all = uint32_t(edges.size());
            edges.insert(edges.end(), selected.begin(), selected.end());
            g.edge_ranges["selected_edges"] = {n_all, n_selected_edge_indices};
            g.edge_ranges["selected_vertices"] = {n_all + n_selected_edge_indices, uint32_t(selected.size()) - n_selected_edge_indices};
            b.upload(g.edges, edges);
            st.selected_elements = std::move(selected);
        }
    }
    const size_t nv = seams.render_vertices(n_mesh_vertices);
    if (geom) {
        std::vector<float> nrm(n_mesh_vertices * 3, 0.f);
        std::vector<double> acc(n_mesh_vertices * 3, 0.0);
        // Summed in face order, whatever order the triangles are drawn in: the same normals before and after a reorder.
        for_each_fan_triangle(mesh, [&](auto, auto h0, auto h1, auto h2) {
            const typename MO::Mesh::VertexHandle c[3] = {mesh.to_vertex_handle(h0), mesh.to_vertex_handle(h1), mesh.to_vertex_handle(h2)};
            const auto& p0 = mesh.point(c[0]);
            auto n = OpenMesh::cross(mesh.point(c[1]) - p0, mesh.point(c[2]) - p0);  // area weighted
            for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 3; ++k) acc[size_t(c[i].idx()) * 3 + k] += n[k];
        });
        for (size_t v = 0; v < n_mesh_vertices; ++v) {
            double l = std::sqrt(acc[3 * v] * acc[3 * v] + acc[3 * v + 1] * acc[3 * v + 1] + acc[3 * v + 2] * acc[3 * v + 2]);
            if (l > 0)
                for (int k = 0; k < 3; ++k) nrm[3 * v + k] = float(acc[3 * v + k] / l);
        }
        seams.extend(nrm, 3);
        b.upload(g.positions, positions());
        b.upload(g.normals, nrm);
        g.has_texcoords = mesh.has_vertex_texcoords2D() || corner_uv;
        if (corner_uv) {
            b.upload(g.texcoords, seams.uv);
        } else if (g.has_texcoords) {
            std::vector<float> uv(nv * 2);
            for (auto v : mesh.vertices())
                for (int k = 0; k < 2; ++k) uv[size_t(v.idx()) * 2 + k] = mesh.texcoord2D(v)[k];
            b.upload(g.texcoords, uv);
        }
    }
    if (sel) {
        auto& o = const_cast<MO&>(obj);
        const uint8_t* fs = o.face_selection_data();
        std::vector<uint32_t> packed((tri_face.size() + 3) / 4, 0u);
        bool selected = false;
        for (size_t t = 0; t < tri_face.size(); ++t)
            if (fs && fs[tri_face[t]]) {
                packed[t >> 2] |= 1u << ((t & 3) * 8);
                selected = true;
            }
        g.has_selection = selected;
        b.upload(g.face_selection, packed);
    }
    if (color) {
        g.has_vertex_colors = obj.has_vertex_colors();
        g.has_face_colors = obj.has_face_colors();
        std::vector<uint32_t> vc, fc;
        if (g.has_vertex_colors) {
            vc.resize(n_mesh_vertices);
            for (auto v : mesh.vertices()) vc[size_t(v.idx())] = pack(mesh.color(v));
            seams.extend(vc, 1);
        }
        if (g.has_face_colors) {
            fc.resize(tri_face.size());
            for (size_t t = 0; t < tri_face.size(); ++t) fc[t] = pack(mesh.color(typename MO::Mesh::FaceHandle(int(tri_face[t]))));
        }
        b.upload(g.colors, vc);
        b.upload(g.face_data, fc);
    }
}

template <class MO>
class MeshGpu final : public GpuGeometryBuilder {
public:
    void update(const DataObject& obj, GpuBuild& b) const override {
        const auto* mesh = dynamic_cast<const MO*>(&obj);
        if (!mesh) throw InvalidInput(std::string(MO::kTypeName) + " GPU geometry cannot draw a " + obj.type_name());
        if (!b.state) b.state = std::make_unique<MeshGpuState>();
        auto& st = static_cast<MeshGpuState&>(*b.state);
        // Halfedge texcoords change with geometry updates, and the seams decide the triangles' render vertices.
        if (b.geometry_changed && !b.topology && (!st.seams.source.empty() || has_corner_texcoords(mesh->mesh())))
            b.topology = b.selection = b.color = true;
        update_mesh(b, st, *mesh);
    }
};

}  // namespace

std::shared_ptr<const GpuGeometryBuilder> triangle_mesh_gpu() { return std::make_shared<MeshGpu<TriangleMeshObject>>(); }
std::shared_ptr<const GpuGeometryBuilder> poly_mesh_gpu() { return std::make_shared<MeshGpu<PolyMeshObject>>(); }

}  // namespace of

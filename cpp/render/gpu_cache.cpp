#include "openflipper/render/gpu_cache.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "openflipper/render/seam_split.h"
#include "openflipper/types/mesh_object.h"
#include "openflipper/types/point_cloud.h"

namespace of {

struct GpuCache::Entry {
    GpuGeometry g;
    ObjectId id = kNoObject;
    uint64_t topo = ~0ull, geom = ~0ull, sel = ~0ull, color = ~0ull, normals = ~0ull;
    std::vector<uint32_t> tri_indices;   // optimized order
    std::vector<uint32_t> tri_face;      // triangle -> face
    SeamSplit seams;                     // meshes with halfedge texcoords
    uint64_t last_bytes = 0;
    uint64_t lines_version = 0;
    IndexStats stats;
};

GpuCache::GpuCache(Backend& b) : backend_(b) {}

static void destroy_buffers(Backend& b, const GpuGeometry& g) {
    for (BufferHandle h : {g.positions, g.normals, g.colors, g.texcoords, g.triangles, g.edges, g.face_data, g.face_selection})
        if (h.valid()) b.destroy_buffer(h);
}

GpuCache::~GpuCache() {
    for (auto& [k, e] : entries_) destroy_buffers(backend_, e->g);
    for (auto& [serial, t] : textures_) backend_.destroy_texture(t.handle);
}

TextureHandle GpuCache::texture(const TextureImage& image) {
    auto it = textures_.find(image.serial);
    if (it == textures_.end()) {
        if (textures_.size() >= kMaxTextures) {
            auto oldest = std::min_element(textures_.begin(), textures_.end(),
                                           [](auto& a, auto& b) { return a.second.last_use < b.second.last_use; });
            backend_.destroy_texture(oldest->second.handle);
            textures_.erase(oldest);
        }
        it = textures_.emplace(image.serial, CachedTexture{backend_.create_texture(image.width, image.height, image.rgba.data())}).first;
    }
    it->second.last_use = ++texture_uses_;
    return it->second.handle;
}

namespace {

uint32_t pack_color(const OpenMesh::Vec4f& c) {
    auto u = [](float f) { return uint32_t(std::lround(std::fmin(std::fmax(f, 0.f), 1.f) * 255.f)); };
    return u(c[0]) | (u(c[1]) << 8) | (u(c[2]) << 16) | (u(c[3]) << 24);
}

// Texcoords per halfedge only (vertex texcoords win when a mesh has both).
template <class Mesh>
bool has_corner_texcoords(const Mesh& mesh) {
    return mesh.has_halfedge_texcoords2D() && !mesh.has_vertex_texcoords2D();
}

bool has_corner_texcoords(const DataObject& obj) {
    if (const auto* tm = as_triangle_mesh(&obj)) return has_corner_texcoords(tm->mesh());
    if (const auto* pm = as_poly_mesh(&obj)) return has_corner_texcoords(pm->mesh());
    return false;
}

template <class T>
void put(Backend& b, BufferHandle& h, const std::vector<T>& v, uint64_t& bytes) {
    if (!h.valid()) h = b.create_buffer();
    size_t n = v.size() * sizeof(T);
    if (n == 0) {  // keep buffers non-empty so storage bindings are valid
        const std::vector<T> one(16 / sizeof(T) + 1);
        b.upload(h, one.data(), one.size() * sizeof(T));
        bytes += one.size() * sizeof(T);
        return;
    }
    b.upload(h, v.data(), n);
    bytes += n;
}

}  // namespace

// Builds/updates a mesh entry.
template <class MO>
static void update_mesh_entry(Backend& b, GpuGeometry& g, std::vector<uint32_t>& tris, std::vector<uint32_t>& tri_face,
                              SeamSplit& seams, IndexStats& stats, uint64_t& bytes, const MO& obj, bool topo, bool geom,
                              bool sel, bool color, bool optimize) {
    const auto& mesh = obj.mesh();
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
        tris.clear();
        tri_face.clear();
        std::vector<float> uv;  // per corner, with corner_uv
        auto corner = [&](auto h) {
            tris.push_back(uint32_t(mesh.to_vertex_handle(h).idx()));
            if (corner_uv) uv.insert(uv.end(), mesh.texcoord2D(h).data(), mesh.texcoord2D(h).data() + 2);
        };
        for (auto f : mesh.faces()) {
            auto h0 = mesh.halfedge_handle(f);
            auto h = mesh.next_halfedge_handle(h0);
            for (auto hn = mesh.next_halfedge_handle(h); hn != h0; h = hn, hn = mesh.next_halfedge_handle(hn)) {
                corner(h0), corner(h), corner(hn);
                tri_face.push_back(uint32_t(f.idx()));
            }
        }
        seams = corner_uv ? split_seams(tris, uv, n_mesh_vertices) : SeamSplit{};
        const size_t nv = seams.render_vertices(n_mesh_vertices);  // more than the mesh's at texture seams
        stats.acmr_before = stats.acmr_after = tris.empty() ? 0 : meshopt_analyzeVertexCache(tris.data(), tris.size(), nv, 32, 0, 0).acmr;
        if (optimize && !tris.empty() && nv > 0) {
            std::vector<uint32_t> opt(tris.size());
            meshopt_optimizeVertexCache(opt.data(), tris.data(), tris.size(), nv);
            std::vector<uint32_t> od(tris.size());
            meshopt_optimizeOverdraw(od.data(), opt.data(), opt.size(), positions().data(), nv, 12, 1.05f);
            // Recover triangle -> face for the new order (triangles keep their vertex order).
            std::unordered_map<uint64_t, uint32_t> face_of;
            face_of.reserve(tri_face.size() * 2);
            auto key = [&](uint32_t a, uint32_t c, uint32_t d) { return (uint64_t(a) * nv + c) * nv + d; };
            for (size_t t = 0; t < tri_face.size(); ++t) face_of.emplace(key(tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]), tri_face[t]);
            for (size_t t = 0; t < tri_face.size(); ++t) {
                // meshoptimizer may rotate a triangle's vertices; try the three rotations.
                uint32_t a = od[3 * t], c = od[3 * t + 1], d = od[3 * t + 2];
                auto it = face_of.find(key(a, c, d));
                if (it == face_of.end()) it = face_of.find(key(c, d, a));
                if (it == face_of.end()) it = face_of.find(key(d, a, c));
                tri_face[t] = it == face_of.end() ? 0 : it->second;
            }
            tris.swap(od);
            stats.acmr_after = meshopt_analyzeVertexCache(tris.data(), tris.size(), nv, 32, 0, 0).acmr;
        }
        put(b, g.triangles, tris, bytes);
        std::vector<uint32_t> edges;
        edges.reserve(mesh.n_edges() * 2);
        for (auto e : mesh.edges()) {
            auto h = mesh.halfedge_handle(e, 0);
            edges.push_back(uint32_t(mesh.from_vertex_handle(h).idx()));
            edges.push_back(uint32_t(mesh.to_vertex_handle(h).idx()));
        }
        put(b, g.edges, edges, bytes);
        g.n_triangle_indices = uint32_t(tris.size());
        g.n_edge_indices = uint32_t(edges.size());
        g.n_vertices = uint32_t(n_mesh_vertices);  // points and edges: the mesh's own vertices
    }
    const size_t nv = seams.render_vertices(n_mesh_vertices);
    // A render vertex's mesh vertex (copies at seams share their original's position and normal).
    auto mesh_vertex = [&](uint32_t r) { return r < n_mesh_vertices ? r : seams.source[r - n_mesh_vertices]; };
    if (geom) {
        std::vector<float> nrm(n_mesh_vertices * 3, 0.f);
        std::vector<double> acc(n_mesh_vertices * 3, 0.0);
        for (size_t t = 0; t + 2 < tris.size(); t += 3) {
            const uint32_t c[3] = {mesh_vertex(tris[t]), mesh_vertex(tris[t + 1]), mesh_vertex(tris[t + 2])};
            const auto& p0 = mesh.point(typename MO::Mesh::VertexHandle(int(c[0])));
            const auto& p1 = mesh.point(typename MO::Mesh::VertexHandle(int(c[1])));
            const auto& p2 = mesh.point(typename MO::Mesh::VertexHandle(int(c[2])));
            auto n = OpenMesh::cross(p1 - p0, p2 - p0);  // area weighted
            for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 3; ++k) acc[size_t(c[i]) * 3 + k] += n[k];
        }
        for (size_t v = 0; v < n_mesh_vertices; ++v) {
            double l = std::sqrt(acc[3 * v] * acc[3 * v] + acc[3 * v + 1] * acc[3 * v + 1] + acc[3 * v + 2] * acc[3 * v + 2]);
            if (l > 0)
                for (int k = 0; k < 3; ++k) nrm[3 * v + k] = float(acc[3 * v + k] / l);
        }
        seams.extend(nrm, 3);
        put(b, g.positions, positions(), bytes);
        put(b, g.normals, nrm, bytes);
        g.has_texcoords = mesh.has_vertex_texcoords2D() || corner_uv;
        if (corner_uv) {
            put(b, g.texcoords, seams.uv, bytes);
        } else if (g.has_texcoords) {
            std::vector<float> uv(nv * 2);
            for (auto v : mesh.vertices())
                for (int k = 0; k < 2; ++k) uv[size_t(v.idx()) * 2 + k] = mesh.texcoord2D(v)[k];
            put(b, g.texcoords, uv, bytes);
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
        put(b, g.face_selection, packed, bytes);
    }
    if (color) {
        g.has_vertex_colors = obj.has_vertex_colors();
        g.has_face_colors = obj.has_face_colors();
        std::vector<uint32_t> vc, fc;
        if (g.has_vertex_colors) {
            vc.resize(n_mesh_vertices);
            for (auto v : mesh.vertices()) vc[size_t(v.idx())] = pack_color(mesh.color(v));
            seams.extend(vc, 1);
        }
        if (g.has_face_colors) {
            fc.resize(tri_face.size());
            for (size_t t = 0; t < tri_face.size(); ++t) fc[t] = pack_color(mesh.color(typename MO::Mesh::FaceHandle(int(tri_face[t]))));
        }
        put(b, g.colors, vc, bytes);
        put(b, g.face_data, fc, bytes);
    }
}

GpuGeometry GpuCache::geometry(const DataObject& obj) {
    auto& slot = entries_[&obj];
    if (!slot) slot = std::make_unique<Entry>();
    Entry& e = *slot;
    uint64_t topo = obj.version(UpdateType::Topology), geom = obj.version(UpdateType::Geometry) + obj.version(UpdateType::Normals),
             sel = obj.version(UpdateType::Selection), col = obj.version(UpdateType::Color);
    bool t = topo != e.topo || e.id != obj.id(), gm = t || geom != e.geom, s = t || sel != e.sel, c = t || col != e.color;
    // Halfedge texcoords change with geometry updates, and the seams decide the triangles' render vertices.
    if (gm && !t && (!e.seams.source.empty() || has_corner_texcoords(obj))) t = s = c = true;
    e.last_bytes = 0;
    if (!(t || gm || s || c)) return e.g;
    if (auto* tm = as_triangle_mesh(&obj)) {
        update_mesh_entry(backend_, e.g, e.tri_indices, e.tri_face, e.seams, e.stats, e.last_bytes, *tm, t, gm, s, c, optimize_);
    } else if (auto* pm = as_poly_mesh(&obj)) {
        update_mesh_entry(backend_, e.g, e.tri_indices, e.tri_face, e.seams, e.stats, e.last_bytes, *pm, t, gm, s, c, optimize_);
    } else if (auto* pc = as_point_cloud(&obj)) {
        if (gm) {
            std::vector<float> pos(pc->positions.begin(), pc->positions.end());
            put(backend_, e.g.positions, pos, e.last_bytes);
            e.g.n_vertices = uint32_t(pc->size());
        }
        if (c) {
            e.g.has_vertex_colors = pc->has_colors();
            std::vector<uint32_t> vc;
            for (size_t i = 0; pc->has_colors() && i < pc->size(); ++i)
                vc.push_back(pack_color({pc->colors[4 * i], pc->colors[4 * i + 1], pc->colors[4 * i + 2], pc->colors[4 * i + 3]}));
            put(backend_, e.g.colors, vc, e.last_bytes);
        }
    }
    e.topo = topo;
    e.id = obj.id();
    e.geom = geom;
    e.sel = sel;
    e.color = col;
    return e.g;
}

GpuGeometry GpuCache::lines(const void* key, const std::vector<float>& xyz, uint64_t version) {
    auto& slot = entries_[key];
    if (!slot) slot = std::make_unique<Entry>();
    Entry& e = *slot;
    e.last_bytes = 0;
    if (e.lines_version != version) {
        put(backend_, e.g.positions, xyz, e.last_bytes);
        e.g.n_vertices = uint32_t(xyz.size() / 3);
        e.lines_version = version;
    }
    return e.g;
}

uint64_t GpuCache::last_upload_bytes(const DataObject& obj) const {
    auto it = entries_.find(&obj);
    return it == entries_.end() ? 0 : it->second->last_bytes;
}

IndexStats GpuCache::index_stats(const DataObject& obj) const {
    auto it = entries_.find(&obj);
    return it == entries_.end() ? IndexStats{} : it->second->stats;
}

std::vector<uint32_t> GpuCache::triangle_faces(const DataObject& obj) const {
    auto it = entries_.find(&obj);
    return it == entries_.end() ? std::vector<uint32_t>{} : it->second->tri_face;
}

void GpuCache::forget(const void* key) {
    auto it = entries_.find(key);
    if (it == entries_.end()) return;
    destroy_buffers(backend_, it->second->g);
    entries_.erase(it);
}

}  // namespace of

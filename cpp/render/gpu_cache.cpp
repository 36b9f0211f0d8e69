#include "openflipper/render/gpu_cache.h"

#include <algorithm>
#include <cmath>
#include <shared_mutex>

#include "openflipper/core/data_lock.h"
#include "openflipper/core/type_registry.h"
#include "openflipper/scenegraph/object_node.h"

namespace of {

struct GpuCache::Entry {
    GpuGeometry g;
    ObjectId id = kNoObject;
    uint64_t topo = ~0ull, geom = ~0ull, sel = ~0ull, color = ~0ull;
    std::vector<uint32_t> tri_face;  // drawn triangle -> primitive
    std::unique_ptr<GpuBuilderState> state;
    uint64_t last_bytes = 0;
    uint64_t lines_version = 0;
    IndexStats stats;
    struct Derived {
        BufferHandle buffer;
        uint64_t geom = ~0ull, tag = 0;
    };
    std::map<std::string, Derived> derived;  // GpuCache::derived, by name
};

uint32_t pack_rgba8(float r, float g, float b, float a) {
    auto u = [](float f) { return uint32_t(std::lround(std::fmin(std::fmax(f, 0.f), 1.f) * 255.f)); };
    return u(r) | (u(g) << 8) | (u(b) << 16) | (u(a) << 24);
}

GpuCache::GpuCache(Backend& b) : backend_(b) {}

void GpuCache::destroy_buffers(const Entry& e) {
    Backend& b = backend_;
    const GpuGeometry& g = e.g;
    for (BufferHandle h : {g.positions, g.normals, g.colors, g.texcoords, g.triangles, g.edges, g.face_data, g.face_selection})
        if (h.valid()) b.destroy_buffer(h);
    for (auto& [name, d] : e.derived)
        if (d.buffer.valid()) b.destroy_buffer(d.buffer);
}

GpuCache::~GpuCache() {
    for (auto& [k, e] : entries_) destroy_buffers(*e);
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

std::shared_ptr<const GpuGeometryBuilder> builder_of(const DataObject& obj) {
    const std::string& type = obj.type_name();
    std::shared_ptr<const GpuGeometryBuilder> b;
    if (TypeRegistry::instance().has(type)) b = TypeRegistry::instance().get(type).hooks.gpu;
    if (!b) warn_once("gpu " + type, "objects of type " + type + " are not drawn: the type has no GPU geometry (TypeHooks::gpu)");
    return b;
}

}  // namespace

GpuGeometry GpuCache::geometry(const DataObject& obj) {
    const auto object_lock = data_lock(obj);
    std::shared_lock reading(*object_lock);  // the data and its versions agree (a job may swap its result in)
    auto& slot = entries_[&obj];
    if (!slot) slot = std::make_unique<Entry>();
    Entry& e = *slot;
    uint64_t topo = obj.version(UpdateType::Topology), geom = obj.version(UpdateType::Geometry) + obj.version(UpdateType::Normals),
             sel = obj.version(UpdateType::Selection),
             col = obj.version(UpdateType::Color) + obj.version(UpdateType::Visibility);
    bool t = topo != e.topo || e.id != obj.id(), gm = t || geom != e.geom, s = t || sel != e.sel, c = t || col != e.color;
    e.last_bytes = 0;
    if (!(t || gm || s || c || (e.state && e.state->background_done()))) return e.g;
    auto builder = builder_of(obj);
    if (!builder) return e.g;
    GpuBuild b{backend_, e.g, e.tri_face, e.stats, e.state};
    b.topology = t;
    b.geometry_changed = gm;
    b.selection = s;
    b.color = c;
    b.optimize = optimize_;
    b.background = background_;
    builder->update(obj, b);
    e.last_bytes = b.bytes;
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
        GpuBuild b{backend_, e.g, e.tri_face, e.stats, e.state};
        b.upload(e.g.positions, xyz);
        e.last_bytes = b.bytes;
        e.g.n_vertices = uint32_t(xyz.size() / 3);
        e.lines_version = version;
    }
    return e.g;
}

BufferHandle GpuCache::derived(const DataObject& obj, const std::string& name, uint64_t tag, const DeriveFloats& make) {
    const auto object_lock = data_lock(obj);
    std::shared_lock reading(*object_lock);
    auto& slot = entries_[&obj];
    if (!slot) slot = std::make_unique<Entry>();
    Entry::Derived& d = slot->derived[name];
    uint64_t geom = obj.version(UpdateType::Geometry) + obj.version(UpdateType::Topology);
    if (d.buffer.valid() && d.geom == geom && d.tag == tag) return d.buffer;
    GpuBuild b{backend_, slot->g, slot->tri_face, slot->stats, slot->state};
    b.upload(d.buffer, make(obj));
    d.geom = geom;
    d.tag = tag;
    return d.buffer;
}

void GpuCache::finish_background(const DataObject& obj) {
    auto it = entries_.find(&obj);
    if (it == entries_.end() || !it->second->state) return;
    it->second->state->wait_background();
    geometry(obj);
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
    destroy_buffers(*it->second);
    entries_.erase(it);
}

}  // namespace of

#pragma once
// GpuCache: GPU buffers of the scene's objects, one entry per object,
// built by the GpuGeometryBuilder of the object's type (TypeHooks::gpu)
// and updated by what changed (compared through DataObject::version; see
// gpu_geometry.h). Counts bytes uploaded per update so tests and the
// benchmark can see it. An object whose type has no builder gets empty
// geometry (nothing drawn) and one warning naming the type.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "openflipper/render/backend.h"
#include "openflipper/render/gpu_geometry.h"
#include "openflipper/scenegraph/node.h"

namespace of {

class GpuCache {
public:
    explicit GpuCache(Backend& b);
    ~GpuCache();
    GpuGeometry geometry(const DataObject& obj);
    GpuGeometry lines(const void* key, const std::vector<float>& xyz, uint64_t version);
    // A float buffer a renderer derives from obj (splat radii estimated from its points), made by
    // make(obj) under obj's read lock and cached under `name` with obj's buffers: made again when
    // obj's geometry changes or `tag` (the parameters it was made with) differs.
    using DeriveFloats = std::function<std::vector<float>(const DataObject&)>;
    BufferHandle derived(const DataObject& obj, const std::string& name, uint64_t tag, const DeriveFloats& make);
    // The GPU texture of an image, uploaded once per image serial; the least recently used beyond
    // kMaxTextures are freed (objects replace their images, old serials never come back).
    TextureHandle texture(const TextureImage& image);
    static constexpr size_t kMaxTextures = 64;
    // Bytes the last update of obj uploaded (0 if nothing was stale).
    uint64_t last_upload_bytes(const DataObject& obj) const;
    IndexStats index_stats(const DataObject& obj) const;
    // Drawn triangle -> face (the type's primitive) of obj, in the uploaded order: decodes gl_PrimitiveID (GPU picking).
    std::vector<uint32_t> triangle_faces(const DataObject& obj) const;
    void forget(const DataObject& obj) { forget(static_cast<const void*>(&obj)); }
    void forget(const void* key);  // an object's or a set of lines' buffers
    void set_optimize(bool on) { optimize_ = on; }  // meshoptimizer index reordering (default on)
    // The overdraw step of the index reordering in the background (default off): the first frames
    // draw the vertex-cache order, a later geometry() swaps the final one in; off, geometry() makes
    // the final order before it returns. On 2 busy cores the background step slowed the first frame.
    void set_background_optimize(bool on) { background_ = on; }
    // Waits for obj's background work and takes it in (the buffers are then final).
    void finish_background(const DataObject& obj);

private:
    struct Entry;
    void destroy_buffers(const Entry& e);
    Backend& backend_;
    std::map<const void*, std::unique_ptr<Entry>> entries_;
    struct CachedTexture {
        TextureHandle handle;
        uint64_t last_use = 0;
    };
    std::map<uint64_t, CachedTexture> textures_;  // by image serial
    uint64_t texture_uses_ = 0;
    bool optimize_ = true;
    bool background_ = false;
};

}  // namespace of

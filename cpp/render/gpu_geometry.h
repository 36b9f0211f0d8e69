#pragma once
// GpuGeometryBuilder: how a data type's GPU buffers are built and kept up
// to date (the TypeHooks::gpu slot). The GpuCache keeps one entry per
// object, compares the object's versions (DataObject::version) with those
// it last built from, and hands the builder a GpuBuild saying what is
// stale; the builder uploads what it needs through it:
//   topology  -> everything (index buffers, primitive order)
//   geometry  -> positions and normals (geometry or normals versions)
//   selection -> what shows the selection
//   color     -> colors (also after a visibility change: what an object shows of
//                itself, such as a volume mesh's cut, may go with it)
// A builder may widen the set (a mesh with texture seams rebuilds
// everything when its geometry changes).
#include <cstdint>
#include <memory>
#include <vector>

#include "openflipper/render/backend.h"
#include "openflipper/scenegraph/node.h"

namespace of {

struct IndexStats {
    double acmr_before = 0, acmr_after = 0;  // average cache miss ratio (32-entry FIFO)
    double overdraw_before = 0, overdraw_after = 0;
};

// A builder's own state kept with an object's entry between updates (a mesh's texture seams).
// Work a builder left running in the background (a mesh's index optimization) is taken in by
// the first update after it finished: the cache then calls update with nothing stale.
struct GpuBuilderState {
    virtual ~GpuBuilderState() = default;
    virtual bool background_done() const { return false; }  // finished work waits to be taken in
    virtual void wait_background() const {}                 // blocks until running work is done
};

struct GpuBuild {
    Backend& backend;
    GpuGeometry& geometry;                       // the entry's buffers and counts
    std::vector<uint32_t>& triangle_primitive;   // drawn triangle -> the type's primitive (face), for GPU picking
    IndexStats& stats;                           // index-order statistics, where the builder optimizes
    std::unique_ptr<GpuBuilderState>& state;     // null on the first build
    bool topology = false, geometry_changed = false, selection = false, color = false;  // what is stale
    bool optimize = true;                        // reorder indices for the vertex cache (meshoptimizer)
    bool background = false;                     // its overdraw step on a worker thread, the cache order drawn until done
    uint64_t bytes = 0;                          // bytes uploaded, counted by upload()

    // Replaces buffer h's contents by v (creating h on first use); an empty
    // v uploads a few zero bytes, so storage bindings stay valid.
    template <class T>
    void upload(BufferHandle& h, const std::vector<T>& v) {
        if (!h.valid()) h = backend.create_buffer();
        if (v.empty()) {
            const std::vector<T> one(16 / sizeof(T) + 1);
            backend.upload(h, one.data(), one.size() * sizeof(T));
            bytes += one.size() * sizeof(T);
            return;
        }
        backend.upload(h, v.data(), v.size() * sizeof(T));
        bytes += v.size() * sizeof(T);
    }
};

class GpuGeometryBuilder {
public:
    virtual ~GpuGeometryBuilder() = default;
    // Brings b.geometry up to date with obj for the stale parts of b. Throws
    // InvalidInput (naming the type and what is wrong) for data it cannot draw.
    virtual void update(const DataObject& obj, GpuBuild& b) const = 0;
};

// RGBA in 0..1 -> RGBA8 packed as uint32 (red in the low byte), rounded and clamped.
uint32_t pack_rgba8(float r, float g, float b, float a);

}  // namespace of

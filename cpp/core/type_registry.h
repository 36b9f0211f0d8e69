#pragma once
// TypeRegistry: the one table of data types and their hooks. A type
// (TriangleMesh, PointCloud, a plug-in's own, one defined in Python)
// registers here by name with what the rest of the framework needs to
// handle it; the scene, the recorder, the scene graph, the renderers and
// selection look its hooks up here and never switch on type names.
//
// Hooks of modules the core does not know (scene-graph nodes, GPU
// geometry, selectors) are pointers to interfaces those modules define;
// they are only forward-declared here, so the core stays free of GL. A
// hook may be attached after the type is registered (the selection
// plug-in adds the mesh selectors), and an empty hook means "not
// supported": the caller reports that, naming the type.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "openflipper/core/array.h"
#include "openflipper/core/data_object.h"
#include "openflipper/core/value.h"

namespace of {

class NodeFactory;         // scenegraph/: makes the node that emits an object's render objects
class GpuGeometryBuilder;  // render/: builds and updates an object's GPU buffers
namespace sel {
class Selector;            // selection/: primitives, metaphors, picking
}

// An object's whole data as named arrays plus scalar attributes: what an
// `add` command carries so a replay (or another instance) rebuilds the
// object bit for bit.
struct EncodedObject {
    std::string type;                     // registered type name
    std::map<std::string, NdArray> arrays;  // "points", "face_indices", ...
    ValueDict attributes;                      // small scalars ("degree", ...)
};

// One array of an object's own storage that Python sees as a writable
// numpy view. The recorder watches these for writes that were not
// announced, and replays record them by name through assign_array.
struct ArraySlot {
    std::string name;             // "points", "vertex_colors", "selection.vertices"
    void* data = nullptr;         // the object's storage (valid until its next topology change)
    DType dtype = DType::Float64;
    std::vector<int64_t> shape;
    UpdateType update = UpdateType::Geometry;  // what a write through it changes
};

struct TypeHooks {
    // An empty object of the type.
    std::function<std::unique_ptr<DataObject>()> create;
    // Counts and measures for info(): ints stay ints ("vertices": 740).
    std::function<ValueDict(const DataObject&)> info;
    // The whole data, and an object built from it (throws InvalidInput on
    // arrays that do not fit the type, naming the array).
    std::function<EncodedObject(const DataObject&)> encode;
    std::function<std::unique_ptr<DataObject>(const EncodedObject&)> decode;
    // The arrays Python may write through views.
    std::function<std::vector<ArraySlot>(DataObject&)> arrays;
    // Replaces the contents of one named array (same shape and dtype as its
    // slot; InvalidInput otherwise, nothing changed). A type may also accept
    // names that are not slots (arrays it creates, or keeps as a copy).
    std::function<void(DataObject&, const std::string& name, const NdArray&)> assign_array;
    // Recomputes what depends on a change announced by obj.update(what)
    // (meshes: the normals after GEOMETRY, unless NORMALS is announced too).
    // Live and replayed announcements run it alike.
    std::function<void(DataObject&, UpdateType)> derive;
    // Draw modes the type supports ("points", "wireframe", "flat", ...).
    std::vector<std::string> draw_modes;
    std::shared_ptr<const NodeFactory> node;
    std::shared_ptr<const GpuGeometryBuilder> gpu;
    std::shared_ptr<const sel::Selector> selector;
};

struct TypeInfo {
    std::string name;         // "TriangleMesh"
    std::string description;  // one line
    TypeHooks hooks;
};

class TypeRegistry {
public:
    static TypeRegistry& instance();

    // Registers a type; registering the same name twice throws PluginError.
    void add(TypeInfo info);
    void remove(const std::string& name);
    bool has(const std::string& name) const;
    // A copy of the type's entry (hooks may change while it is used); throws InvalidInput naming the known types.
    TypeInfo get(const std::string& name) const;
    std::vector<std::string> names() const;

    // Attaches one hook to a registered type (InvalidInput if the type is unknown).
    void set_info(const std::string& name, std::function<ValueDict(const DataObject&)> fn);
    void set_node(const std::string& name, std::shared_ptr<const NodeFactory> node);
    void set_gpu(const std::string& name, std::shared_ptr<const GpuGeometryBuilder> gpu);
    void set_selector(const std::string& name, std::shared_ptr<const sel::Selector> selector);
    // The whole hook set at once (a type defined in Python sets its hooks this way).
    void set_hooks(const std::string& name, TypeHooks hooks);

private:
    TypeInfo& entry(const std::string& name);  // mutex_ held; throws InvalidInput

    mutable std::mutex mutex_;
    std::map<std::string, TypeInfo> types_;
};

}  // namespace of

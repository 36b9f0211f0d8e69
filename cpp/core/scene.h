#pragma once
// Scene: owns its objects, its event bus, its undo history and its command
// recorder. Several scenes may live in one process; ids are per scene,
// starting at 1.
//
// The changing calls below each record one command (recorder.h) after they
// succeeded; a call that throws changes nothing and records nothing.
// Calls made while another recorded call runs on the same thread (inside
// a plug-in function) are part of that call's command. updated() only
// announces: C++ code that changed an object inside a recorded call uses it.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "openflipper/core/backup.h"
#include "openflipper/core/data_object.h"
#include "openflipper/core/event_bus.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/recorder.h"
#include "openflipper/core/value.h"

namespace of {

// Registers the core's own types (Group) in the TypeRegistry, once, so that
// they are recorded and replayed like any other; every Scene calls it.
void register_core_types();

class Scene {
public:
    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // Takes ownership, assigns the next id, publishes ObjectAdded. The
    // parent must be a Group of this scene (checked first: on error nothing is added).
    ObjectId add(std::unique_ptr<DataObject> obj, ObjectId parent = kNoObject);
    // Adds an object that Python (or another owner) also holds; it must not be in a scene.
    ObjectId add_shared(std::shared_ptr<DataObject> obj, ObjectId parent = kNoObject);
    // Removes an object (and a group's children); handles to it become invalid.
    void remove(ObjectId id);
    void clear();
    void set_parent(ObjectId id, ObjectId group);  // group must be a Group (or kNoObject)

    // Loads a file through the file plug-ins and adds the object.
    ObjectId load(const std::string& path, const FileOptions& opts = {});
    void save(ObjectId id, const std::string& path, const FileOptions& opts = {}) const;  // not a change: not recorded

    // One of the properties every object has (object_properties.h).
    void set_property(ObjectId id, const std::string& name, const Value& value);
    // Copies value into the named array of the object's type (its assign_array
    // hook) and announces the array's update. op: "set_array", or "write" for
    // a write through a view that is replayed.
    void set_array(ObjectId id, const std::string& name, const NdArray& value, const std::string& op = "set_array");
    // obj.update(what): the type derives what depends on the change (its
    // derive hook: meshes recompute normals after GEOMETRY unless NORMALS is
    // announced too), then updated().
    void announce(ObjectId id, UpdateType what);

    // Undo history (per object), recorded.
    void undo(ObjectId id);
    void redo(ObjectId id);
    void backup(ObjectId id, const std::string& description);

    bool contains(ObjectId id) const;
    DataObject& object(ObjectId id) const;              // throws ObjectDeletedError / InvalidInput
    std::shared_ptr<DataObject> shared(ObjectId id) const;  // keeps the data alive for views
    std::vector<ObjectId> ids() const;                  // in id order
    std::vector<ObjectId> children(ObjectId group) const;

    // Announces a change: bumps the object's versions, publishes ObjectUpdated. Not recorded.
    void updated(ObjectId id, UpdateType type);

    // The transform from an object's coordinates to the world's: its groups'
    // transforms, outermost first, times its own (groups' transforms are inherited).
    std::array<double, 16> world_transform(ObjectId id) const;
    // True when the object and every group above it are visible (a hidden group hides its subtree).
    bool shown(ObjectId id) const;

    // Bounding box of all shown objects, world transforms applied.
    BoundingBox bounding_box() const;

    EventBus& events() { return events_; }
    BackupStore& backups() { return backups_; }  // per-object undo/redo history
    Recorder& recorder() { return recorder_; }
    const Recorder& recorder() const { return recorder_; }

    ObjectId next_id() const { return next_id_; }

private:
    void check_group(ObjectId id, ObjectId group) const;  // mutex_ held
    void detach_all();

    mutable std::recursive_mutex mutex_;
    std::map<ObjectId, std::shared_ptr<DataObject>> objects_;
    ObjectId next_id_ = 1;
    EventBus events_;
    BackupStore backups_;
    Recorder recorder_{*this};
};

// obj's world transform: its scene's world_transform, or its own transform outside a scene.
std::array<double, 16> world_transform(const DataObject& obj);

}  // namespace of

#pragma once
// Scene: owns its objects, its event bus and its script log. Several
// scenes may live in one process; ids are per scene, starting at 1, so a
// replayed script log addresses the same objects.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "openflipper/core/backup.h"
#include "openflipper/core/data_object.h"
#include "openflipper/core/event_bus.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/script_log.h"

namespace of {

class Scene {
public:
    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // Takes ownership, assigns the next id, publishes ObjectAdded.
    ObjectId add(std::unique_ptr<DataObject> obj, ObjectId parent = kNoObject);
    // Adds an object that Python (or another owner) also holds; it must not be in a scene.
    ObjectId add_shared(std::shared_ptr<DataObject> obj, ObjectId parent = kNoObject);
    // Removes an object (and a group's children); handles to it become invalid.
    void remove(ObjectId id);
    void clear();

    bool contains(ObjectId id) const;
    DataObject& object(ObjectId id) const;              // throws ObjectDeletedError / InvalidInput
    std::shared_ptr<DataObject> shared(ObjectId id) const;  // keeps the data alive for views
    std::vector<ObjectId> ids() const;                  // in id order
    std::vector<ObjectId> children(ObjectId group) const;
    void set_parent(ObjectId id, ObjectId group);        // group must be a Group (or kNoObject)

    // Loads a file through the file plug-ins and adds the object.
    ObjectId load(const std::string& path, const FileOptions& opts = {});
    void save(ObjectId id, const std::string& path, const FileOptions& opts = {}) const;

    // Announces a change: bumps the object's versions, publishes ObjectUpdated.
    void updated(ObjectId id, UpdateType type);

    // Bounding box of all visible objects, transforms applied.
    BoundingBox bounding_box() const;

    EventBus& events() { return events_; }
    ScriptLog& script_log() { return script_log_; }
    BackupStore& backups() { return backups_; }  // per-object undo/redo history
    const ScriptLog& script_log() const { return script_log_; }

    ObjectId next_id() const { return next_id_; }

private:
    mutable std::recursive_mutex mutex_;
    std::map<ObjectId, std::shared_ptr<DataObject>> objects_;
    ObjectId next_id_ = 1;
    EventBus events_;
    ScriptLog script_log_;
    BackupStore backups_;
};

}  // namespace of

#pragma once
// BackupStore: per-object undo/redo history of DataObject snapshots
// (deep copies from clone(), or the part a change altered), bounded in
// memory. Restoring exchanges the snapshot's data with the existing
// object's (swap_data, swap_part), so its id and every Python handle stay
// valid. Each Scene owns one (Scene::backups()).
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "openflipper/core/data_object.h"
#include "openflipper/core/update_type.h"

namespace of {

class BackupStore {
public:
    struct Entry {
        std::string description;            // "decimater.decimate", "selection"...
        std::unique_ptr<DataObject> state;  // the object's data before the change, or
        std::unique_ptr<DataPart> part;     // just the part `changed` altered
        UpdateType changed = UpdateType::All;
        size_t bytes = 0;
        uint64_t seq = 0;                   // age, for eviction across objects
    };

    // Records obj's current state before a change; clears its redo history.
    // Evicts the oldest entries (of any object) beyond the bounds.
    void snapshot(const DataObject& obj, const std::string& description);

    // Runs fn on a clone of obj; when fn returns, the clone's data and obj's
    // are swapped (the clone, now holding the state before, is the undo
    // step) and `update` is announced on the scene. If fn throws (bad
    // input, Cancelled...), obj is left exactly as it was. Where obj's type
    // can save the part `update` alters (DataObject::save_part; for a change
    // of kind Selection of any type, its selection arrays: arrays_part.h),
    // only that part is saved and copied in, in place. Changes of one object run one
    // at a time: two background jobs on it apply in turn, the second to the
    // first's result; undo and redo wait for a running change.
    void apply(DataObject& obj, const std::string& description, UpdateType update,
               const std::function<void(DataObject& work)>& fn);

    // Restores the state before the last change (undo) or re-applies an
    // undone one (redo) and announces what it changed (Scene::undo records
    // it). Throws InvalidInput when there is nothing to do.
    void undo(DataObject& obj);
    void redo(DataObject& obj);
    // A change made outside apply() (a Python plug-in function), in three
    // steps: begin_change records obj's state and keeps the redo history;
    // commit_change drops the redo history (the change is made); revert_change
    // restores the state recorded and forgets that step (the change failed
    // half-way), so the history is as before begin_change.
    void begin_change(const DataObject& obj, const std::string& description);
    void commit_change(ObjectId id);
    void revert_change(DataObject& obj);

    // Holds off every other change of the object (apply, undo, redo,
    // another holder) for the lock's life; the same thread may nest. The
    // function registry holds it over a call and its recording, so
    // commands stay in the order the changes were made.
    std::unique_lock<std::recursive_mutex> lock_changes(ObjectId id) { return std::unique_lock(change_mutex(id)); }

    size_t undo_count(ObjectId id) const;
    size_t redo_count(ObjectId id) const;
    std::string undo_description(ObjectId id) const;  // of the next undo, or ""
    // Names the last undo step of an object (the recorder gives it its command's label).
    void set_label(ObjectId id, const std::string& label);
    void forget(ObjectId id);                           // drops an object's history
    void clear();

    // Bounds: total bytes over all objects and steps per object.
    void set_limits(size_t max_bytes, size_t max_steps);
    size_t max_bytes() const { return max_bytes_; }
    size_t max_steps() const { return max_steps_; }
    size_t bytes() const;

private:
    struct History {
        std::deque<Entry> undo, redo;
    };
    void push_undo(ObjectId id, Entry e, bool clear_redo = true);
    std::recursive_mutex& change_mutex(ObjectId id);
    void enforce_limits();  // mutex_ held
    void restore(DataObject& obj, bool is_undo);

    mutable std::mutex mutex_;
    std::map<ObjectId, History> histories_;
    std::map<ObjectId, std::unique_ptr<std::recursive_mutex>> change_mutexes_;
    uint64_t clock_ = 0;
    size_t max_bytes_ = size_t(1) << 30;  // 1 GiB
    size_t max_steps_ = 32;
};

}  // namespace of

#include "openflipper/core/backup.h"

#include <mutex>
#include <shared_mutex>

#include "openflipper/core/array_slot_hash.h"
#include "openflipper/core/arrays_part.h"
#include "openflipper/core/concurrent_change_error.h"
#include "openflipper/core/data_lock.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/finite_positions.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/type_registry.h"

namespace of {

namespace {

BackupStore::Entry make_entry(const DataObject& obj, const std::string& description, uint64_t seq) {
    BackupStore::Entry e;
    e.description = description;
    e.state = obj.clone();
    e.bytes = obj.data_bytes();
    e.seq = seq;
    return e;
}

// What a change worked out on a clone must find as it was when it swaps its
// result in: the object's versions (changes announced by setters, update(),
// other functions) and the bytes of its writable arrays (writes through
// numpy views, announced or not).
struct Fingerprint {
    uint64_t versions = 0, arrays = 0;
    bool operator==(const Fingerprint&) const = default;
};

Fingerprint fingerprint(DataObject& obj) {
    Fingerprint f{obj.version(UpdateType::All), 0};
    if (!TypeRegistry::instance().has(obj.type_name())) return f;
    const auto& arrays = TypeRegistry::instance().get(obj.type_name()).hooks.arrays;
    if (!arrays) return f;
    for (const ArraySlot& s : arrays(obj)) f.arrays = f.arrays * 0x100000001b3u ^ slot_hash(s);  // in slot order
    return f;
}

// The part of obj a change of kind `update` alters: the type's own
// (save_part), else for a selection change the selection arrays of its
// type (arrays_part.h), so a selection step of any type keeps its masks
// only and restores them in place.
std::unique_ptr<DataPart> save_changed_part(DataObject& obj, UpdateType update) {
    if (auto part = obj.save_part(update)) return part;
    if (update == UpdateType::Selection) return save_arrays_part(obj, update);
    return nullptr;
}

bool assign_changed_part(DataObject& obj, const DataPart& part, const DataObject& src, UpdateType update) {
    if (dynamic_cast<const ArraysPart*>(&part)) return assign_arrays(obj, src, update);
    return obj.assign_part(src, update);
}

void swap_saved_part(DataObject& obj, DataPart& part) {
    if (auto* arrays = dynamic_cast<ArraysPart*>(&part)) swap_arrays_part(obj, *arrays);
    else obj.swap_part(part);
}

}  // namespace

void BackupStore::push_undo(ObjectId id, Entry e, bool clear_redo) {
    std::lock_guard lock(mutex_);
    e.seq = ++clock_;
    History& h = histories_[id];
    if (clear_redo) h.redo.clear();
    h.undo.push_back(std::move(e));
    enforce_limits();
}

std::recursive_mutex& BackupStore::change_mutex(ObjectId id) {
    std::lock_guard lock(mutex_);
    auto& m = change_mutexes_[id];  // kept for the store's life: a running change may hold it
    if (!m) m = std::make_unique<std::recursive_mutex>();
    return *m;
}

void BackupStore::snapshot(const DataObject& obj, const std::string& description) {
    if (obj.id() == kNoObject) return;  // not in a scene: nothing to undo into
    push_undo(obj.id(), make_entry(obj, description, 0));
    if (Scene* s = obj.scene()) s->recorder().note_backup(obj.id());
}

void BackupStore::apply(DataObject& obj, const std::string& description, UpdateType update,
                        const std::function<void(DataObject& work)>& fn) {
    std::unique_lock<std::recursive_mutex> one_at_a_time;
    if (obj.id() != kNoObject) one_at_a_time = std::unique_lock(change_mutex(obj.id()));
    Scene* const scene = obj.scene();  // obj may leave it while fn runs (a job's object removed)
    const auto lock = data_lock(obj);
    std::unique_ptr<DataObject> work;
    Fingerprint before;
    {
        std::shared_lock reading(*lock);
        work = obj.clone();
        before = fingerprint(obj);
    }
    fn(*work);  // may throw: obj untouched
    require_finite_positions(*work, description + " produced a result that was refused");
    Entry e;
    e.description = description;
    {
        // Readers (renders, picks) see the data before or after, with versions that match it.
        std::unique_lock exchanging(*lock);
        // Edits made while fn ran (a job's) are newer than its result: they stay, the result is dropped.
        if (fingerprint(obj) != before)
            throw ConcurrentChangeError(description + ": object " + std::to_string(obj.id()) + " ('" + obj.name() +
                                        "') was changed while this ran (through a view, a setter, update() or another "
                                        "function); its result was not applied and the object keeps those changes: "
                                        "run it again on the current state");
        std::unique_ptr<DataPart> part = obj.id() == kNoObject ? nullptr : save_changed_part(obj, update);
        if (part && assign_changed_part(obj, *part, *work, update)) {
            e.bytes = part->bytes();
            e.part = std::move(part);
            e.changed = update;
        } else {
            obj.swap_data(*work);  // work now holds the state before: the undo step
            e.bytes = work->data_bytes();
            e.state = std::move(work);
        }
        obj.bump_versions(update);
    }
    if (obj.id() != kNoObject) {
        push_undo(obj.id(), std::move(e));
        // Removed meanwhile: Scene::remove forgets the history after taking the object out, so either it
        // drops this step or the object is already gone here; no step outlives its object.
        if (scene && !scene->contains(obj.id())) forget(obj.id());
    }
    if (Scene* s = obj.scene()) {
        s->recorder().note_backup(obj.id());
        s->events().publish(ObjectUpdated{obj.id(), update});  // the versions were bumped with the exchange
    }
}

void BackupStore::restore(DataObject& obj, bool is_undo) {
    std::lock_guard one_at_a_time(change_mutex(obj.id()));
    Entry target;
    {
        std::lock_guard lock(mutex_);
        auto it = histories_.find(obj.id());
        std::deque<Entry>* src = nullptr;
        if (it != histories_.end()) src = is_undo ? &it->second.undo : &it->second.redo;
        if (!src || src->empty())
            throw InvalidInput(std::string("nothing to ") + (is_undo ? "undo" : "redo") + " for object " +
                               std::to_string(obj.id()) + " ('" + obj.name() + "')");
        target = std::move(src->back());
        src->pop_back();
    }
    // Exchanged in place: target then holds the current part or state.
    try {
        std::unique_lock exchanging(*data_lock(obj));
        if (target.part) {
            swap_saved_part(obj, *target.part);
        } else {
            obj.swap_data(*target.state);
            target.bytes = target.state->data_bytes();
        }
        obj.bump_versions(target.changed);
    } catch (...) {  // the step stays where it was
        std::lock_guard lock(mutex_);
        auto& h = histories_[obj.id()];
        (is_undo ? h.undo : h.redo).push_back(std::move(target));
        throw;
    }
    Entry current = std::move(target);
    const UpdateType changed = current.changed;
    {
        std::lock_guard lock(mutex_);
        current.seq = ++clock_;
        History& h = histories_[obj.id()];
        (is_undo ? h.redo : h.undo).push_back(std::move(current));
        enforce_limits();
    }
    if (Scene* s = obj.scene()) s->events().publish(ObjectUpdated{obj.id(), changed});  // bumped with the exchange
}

void BackupStore::undo(DataObject& obj) { restore(obj, true); }
void BackupStore::redo(DataObject& obj) { restore(obj, false); }

void BackupStore::begin_change(const DataObject& obj, const std::string& description) {
    if (obj.id() == kNoObject) return;
    push_undo(obj.id(), make_entry(obj, description, 0), false);
    if (Scene* s = obj.scene()) s->recorder().note_backup(obj.id());
}

void BackupStore::commit_change(ObjectId id) {
    std::lock_guard lock(mutex_);
    histories_[id].redo.clear();
}

void BackupStore::revert_change(DataObject& obj) {
    std::lock_guard one_at_a_time(change_mutex(obj.id()));
    restore(obj, true);
    std::lock_guard lock(mutex_);
    histories_[obj.id()].redo.pop_back();
}

size_t BackupStore::undo_count(ObjectId id) const {
    std::lock_guard lock(mutex_);
    auto it = histories_.find(id);
    return it == histories_.end() ? 0 : it->second.undo.size();
}

size_t BackupStore::redo_count(ObjectId id) const {
    std::lock_guard lock(mutex_);
    auto it = histories_.find(id);
    return it == histories_.end() ? 0 : it->second.redo.size();
}

std::string BackupStore::undo_description(ObjectId id) const {
    std::lock_guard lock(mutex_);
    auto it = histories_.find(id);
    return it == histories_.end() || it->second.undo.empty() ? std::string() : it->second.undo.back().description;
}

void BackupStore::set_label(ObjectId id, const std::string& label) {
    std::lock_guard lock(mutex_);
    auto it = histories_.find(id);
    if (it != histories_.end() && !it->second.undo.empty()) it->second.undo.back().description = label;
}

void BackupStore::forget(ObjectId id) {
    std::lock_guard lock(mutex_);
    histories_.erase(id);
}

void BackupStore::clear() {
    std::lock_guard lock(mutex_);
    histories_.clear();
}

void BackupStore::set_limits(size_t max_bytes, size_t max_steps) {
    std::lock_guard lock(mutex_);
    max_bytes_ = max_bytes;
    max_steps_ = max_steps;
    enforce_limits();
}

size_t BackupStore::bytes() const {
    std::lock_guard lock(mutex_);
    size_t total = 0;
    for (auto& [_, h] : histories_) {
        for (auto& e : h.undo) total += e.bytes;
        for (auto& e : h.redo) total += e.bytes;
    }
    return total;
}

void BackupStore::enforce_limits() {
    size_t total = 0;
    for (auto& [_, h] : histories_) {
        while (h.undo.size() > max_steps_) h.undo.pop_front();
        while (h.redo.size() > max_steps_) h.redo.pop_front();
        for (auto& e : h.undo) total += e.bytes;
        for (auto& e : h.redo) total += e.bytes;
    }
    while (total > max_bytes_) {
        // The oldest entry of any object: the front of an undo stack, else of a redo stack.
        std::deque<Entry>* oldest = nullptr;
        for (auto& [_, h] : histories_)
            for (auto* q : {&h.undo, &h.redo})
                if (!q->empty() && (!oldest || q->front().seq < oldest->front().seq)) oldest = q;
        if (!oldest) break;
        total -= oldest->front().bytes;
        oldest->pop_front();
    }
}

}  // namespace of

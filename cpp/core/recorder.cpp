#include "openflipper/core/recorder.h"
#include "openflipper/core/recorder_touch.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <exception>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>

#include "openflipper/core/array_slot_hash.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/core/scene.h"

namespace of {

namespace {

// The scopes open on this thread, innermost last (of any scene), and the
// exceptions in flight when each opened (more when it closes: it failed).
thread_local std::vector<Recorder::Scope*> t_scopes;
thread_local std::vector<int> t_uncaught;
// Per open scope: whether it recorded its command.
thread_local std::vector<bool> t_recorded;
// The objects the calls of this thread's outermost scopes changed (their
// command's objects, what they created or backed up, what was announced
// updated on this thread meanwhile): array changes of those are the
// command's own; changes of others were written meanwhile by someone else.
thread_local std::vector<std::pair<const Recorder*, ObjectId>> t_touched;
// Set while a recording scope closes: the objects rebaseline() absorbs.
thread_local const std::vector<ObjectId>* t_own = nullptr;

size_t scope_index(const Recorder::Scope* scope) {
    auto it = std::find(t_scopes.rbegin(), t_scopes.rend(), scope);
    return it == t_scopes.rend() ? t_scopes.size() : size_t(std::distance(t_scopes.begin(), std::next(it).base()));
}

void collect_objects(const Value& v, std::vector<ObjectId>& out) {
    if (auto* r = std::get_if<ObjectRef>(&v)) out.push_back(r->id);
}
// The last command recorded on this thread, and by which recorder.
thread_local const Recorder* t_last_recorder = nullptr;
thread_local std::shared_ptr<const Command> t_last_command;

Recorder::Scope* outermost_scope(const Recorder* r) {
    for (auto* s : t_scopes)
        if (s->outermost() && &s->recorder() == r) return s;
    return nullptr;
}

std::optional<ArraySlot> find_slot(DataObject& obj, const std::string& name) {
    if (!TypeRegistry::instance().has(obj.type_name())) return std::nullopt;
    auto arrays = TypeRegistry::instance().get(obj.type_name()).hooks.arrays;
    if (!arrays) return std::nullopt;
    for (auto& s : arrays(obj))
        if (s.name == name) return s;
    return std::nullopt;
}

// A "write" command holding the slot's current bytes.
Command write_command(ObjectId id, const ArraySlot& s) {
    std::vector<std::byte> bytes(slot_bytes(s));
    if (!bytes.empty()) std::memcpy(bytes.data(), s.data, bytes.size());
    Command c;
    c.op = "write";
    c.params = {{"object", ObjectRef{id}}, {"name", s.name}, {"value", NdArray::from_bytes(s.dtype, s.shape, std::move(bytes))}};
    return c;
}

bool write_all(int fd, const std::string& text) {
    size_t done = 0;
    while (done < text.size()) {
        ssize_t k = ::write(fd, text.data() + done, text.size() - done);
        if (k <= 0) return false;
        done += size_t(k);
    }
    return true;
}

}  // namespace

struct Recorder::Watches {
    struct Entry {
        std::weak_ptr<DataObject> obj;
        int live = 0;           // views handed out and not yet gone
        uint64_t baseline = 0;  // the hash of what is recorded (or was there when the first view was made)
    };
    std::mutex mutex;
    std::map<std::pair<ObjectId, std::string>, Entry> entries;

    void release(ObjectId id, const std::string& slot) {
        std::lock_guard lock(mutex);
        auto it = entries.find({id, slot});
        if (it != entries.end() && it->second.live > 0) --it->second.live;
    }
};

namespace {

struct WatchToken {
    std::weak_ptr<Recorder::Watches> watches;
    ObjectId id;
    std::string slot;
    ~WatchToken() {
        if (auto w = watches.lock()) w->release(id, slot);
    }
};

}  // namespace

Recorder::Scope::Scope(Recorder& r) : recorder_(r), outermost_(outermost_scope(&r) == nullptr) {
    t_scopes.push_back(this);
    t_uncaught.push_back(std::uncaught_exceptions());
    t_recorded.push_back(false);
    if (outermost_) r.flush_writes();
}

Recorder::Scope::~Scope() {
    bool failed = false, recorded = false;
    if (const size_t i = scope_index(this); i < t_scopes.size()) {
        failed = std::uncaught_exceptions() > t_uncaught[i];
        recorded = t_recorded[i];
        t_scopes.erase(t_scopes.begin() + std::ptrdiff_t(i));
        t_uncaught.erase(t_uncaught.begin() + std::ptrdiff_t(i));
        t_recorded.erase(t_recorded.begin() + std::ptrdiff_t(i));
    }
    if (outermost_) {
        std::vector<ObjectId> own;
        for (auto it = t_touched.begin(); it != t_touched.end();) {
            if (it->first == &recorder_) {
                own.push_back(it->second);
                it = t_touched.erase(it);
            } else {
                ++it;
            }
        }
        try {
            // A failed call changed nothing, and a recorded one only its own objects: what changed elsewhere
            // was written by someone else meanwhile (through a view, while a job ran) and is recorded, not
            // absorbed into the baseline. A scope that records nothing silences what ran in it.
            if (failed) {
                recorder_.flush_writes();
            } else {
                t_own = recorded ? &own : nullptr;
                recorder_.rebaseline();
                t_own = nullptr;
            }
        } catch (const std::exception& e) {  // a type hook failing must not end the process in a destructor
            Logger::instance().error("recorder", std::string("watching views failed: ") + e.what());
        }
    }
}

std::shared_ptr<const Command> Recorder::Scope::record(Command c) {
    if (!outermost_) return nullptr;
    c.created = created_;
    if (const size_t i = scope_index(this); i < t_scopes.size()) t_recorded[i] = true;
    std::vector<ObjectId> objects(created_.begin(), created_.end());
    objects.insert(objects.end(), backups_.begin(), backups_.end());
    for (auto& [_, v] : c.params) collect_objects(v, objects);
    for (auto& [_, v] : c.args) collect_objects(v, objects);
    for (ObjectId id : objects) t_touched.emplace_back(&recorder_, id);
    auto rec = recorder_.append(std::move(c));
    t_last_recorder = &recorder_;
    t_last_command = rec;
    std::string label = rec->label();
    for (ObjectId id : backups_) recorder_.scene_.backups().set_label(id, label);
    return rec;
}

Recorder::Recorder(Scene& scene) : scene_(scene), watches_(std::make_shared<Watches>()) {}

Recorder::~Recorder() {
    if (spill_fd_ >= 0) {
        ::close(spill_fd_);
        std::error_code ec;
        std::filesystem::remove(spill_path_, ec);
    }
}

void Recorder::note_created(ObjectId id) {
    if (auto* s = outermost_scope(this)) s->created_.push_back(id);
}

void Recorder::note_backup(ObjectId id) {
    if (auto* s = outermost_scope(this)) s->backups_.push_back(id);
}

std::shared_ptr<const Command> Recorder::append(Command c) {
    std::shared_ptr<const Command> rec;
    {
        std::lock_guard lock(mutex_);
        c.seq = ++seq_;
        rec = std::make_shared<const Command>(std::move(c));
        memory_.push_back(rec);
        memory_bytes_ += rec->bytes();
        if (memory_bytes_ > limit_) spill_locked();
    }
    scene_.events().publish(CommandRecorded{rec});
    return rec;
}

void Recorder::spill_locked() {
    if (spill_fd_ < 0) {
        std::error_code ec;
        auto dir = std::filesystem::temp_directory_path(ec);
        std::string path = (ec ? std::filesystem::path("/tmp") : dir) / "openflipper-log-XXXXXX";
        spill_fd_ = ::mkstemp(path.data());
        if (spill_fd_ < 0) {
            Logger::instance().warning("recorder", "cannot create a spill file in " + path + ": the log stays in memory");
            limit_ = SIZE_MAX;
            return;
        }
        spill_path_ = path;
    }
    while (memory_.size() > 1 && memory_bytes_ > limit_ / 2) {
        const auto& c = memory_.front();
        if (!write_all(spill_fd_, command_to_json_text(*c) + "\n")) {
            Logger::instance().warning("recorder", "cannot write the spill file " + spill_path_ + ": the log stays in memory");
            limit_ = SIZE_MAX;
            return;
        }
        memory_bytes_ -= c->bytes();
        memory_.pop_front();
        ++spilled_;
    }
}

std::vector<std::shared_ptr<const Command>> Recorder::commands() const {
    std::lock_guard lock(mutex_);
    std::vector<std::shared_ptr<const Command>> out;
    out.reserve(spilled_ + memory_.size());
    if (spilled_) {
        off_t end = ::lseek(spill_fd_, 0, SEEK_END);
        std::string text(size_t(std::max<off_t>(end, 0)), '\0');
        size_t done = 0;
        while (done < text.size()) {
            ssize_t k = ::pread(spill_fd_, text.data() + done, text.size() - done, off_t(done));
            if (k <= 0) throw std::runtime_error("cannot read the recorder's spill file " + spill_path_);
            done += size_t(k);
        }
        for (size_t a = 0; a < text.size();) {
            size_t b = text.find('\n', a);
            if (b == std::string::npos) b = text.size();
            if (b > a) out.push_back(std::make_shared<const Command>(command_from_json_text(std::string_view(text).substr(a, b - a))));
            a = b + 1;
        }
    }
    out.insert(out.end(), memory_.begin(), memory_.end());
    return out;
}

size_t Recorder::size() const {
    std::lock_guard lock(mutex_);
    return spilled_ + memory_.size();
}

uint64_t Recorder::last_seq() const {
    std::lock_guard lock(mutex_);
    return seq_;
}

void Recorder::clear() {
    std::lock_guard lock(mutex_);
    memory_.clear();
    memory_bytes_ = 0;
    spilled_ = 0;
    if (spill_fd_ >= 0 && ::ftruncate(spill_fd_, 0) == 0) ::lseek(spill_fd_, 0, SEEK_SET);
}

void Recorder::set_memory_limit(size_t bytes) {
    std::lock_guard lock(mutex_);
    limit_ = bytes;
    if (memory_bytes_ > limit_) spill_locked();
}

size_t Recorder::memory_limit() const {
    std::lock_guard lock(mutex_);
    return limit_;
}

size_t Recorder::memory() const {
    std::lock_guard lock(mutex_);
    return memory_bytes_;
}

size_t Recorder::spilled() const {
    std::lock_guard lock(mutex_);
    return spilled_;
}

std::string Recorder::spill_path() const {
    std::lock_guard lock(mutex_);
    return spill_path_;
}

std::shared_ptr<void> Recorder::watch(const std::shared_ptr<DataObject>& obj, const std::string& slot) {
    if (!obj || obj->scene() != &scene_) return nullptr;
    {
        std::lock_guard lock(watches_->mutex);
        auto [it, fresh] = watches_->entries.try_emplace({obj->id(), slot});
        if (fresh) {
            auto s = find_slot(*obj, slot);
            if (!s) {
                watches_->entries.erase(it);
                return nullptr;
            }
            it->second.obj = obj;
            it->second.baseline = slot_hash(*s);
        }
        ++it->second.live;
    }
    auto token = std::make_shared<WatchToken>();
    token->watches = watches_;
    token->id = obj->id();
    token->slot = slot;
    return token;
}

std::shared_ptr<const Command> Recorder::last_recorded_here() const {
    return t_last_recorder == this ? t_last_command : nullptr;
}

void Recorder::flush_writes() {
    std::vector<Command> writes;
    {
        std::lock_guard lock(watches_->mutex);
        for (auto it = watches_->entries.begin(); it != watches_->entries.end();) {
            auto obj = it->second.obj.lock();
            std::optional<ArraySlot> s;
            if (obj && !obj->deleted() && obj->scene() == &scene_) s = find_slot(*obj, it->first.second);
            if (!s) {
                it = watches_->entries.erase(it);
                continue;
            }
            uint64_t h = slot_hash(*s);
            if (h != it->second.baseline) {
                writes.push_back(write_command(obj->id(), *s));
                it->second.baseline = h;
            }
            if (it->second.live == 0) it = watches_->entries.erase(it);
            else ++it;
        }
    }
    for (auto& c : writes) append(std::move(c));
}

void Recorder::rebaseline() {
    std::vector<Command> writes;  // of objects the closing command did not change (t_own)
    {
        std::lock_guard lock(watches_->mutex);
        for (auto it = watches_->entries.begin(); it != watches_->entries.end();) {
            auto obj = it->second.obj.lock();
            std::optional<ArraySlot> s;
            if (it->second.live > 0 && obj && !obj->deleted() && obj->scene() == &scene_) s = find_slot(*obj, it->first.second);
            if (!s) {
                it = watches_->entries.erase(it);
                continue;
            }
            const uint64_t h = slot_hash(*s);
            const bool others = t_own && std::find(t_own->begin(), t_own->end(), obj->id()) == t_own->end();
            if (others && h != it->second.baseline) {
                writes.push_back(write_command(obj->id(), *s));
            }
            it->second.baseline = h;
            ++it;
        }
    }
    for (auto& c : writes) append(std::move(c));
}

void note_touched_here(const Recorder& r, ObjectId id) {
    if (outermost_scope(&r)) t_touched.emplace_back(&r, id);
}

}  // namespace of

#pragma once
// Recorder: the one command recorder of a Scene. Every scene-changing call
// (registry functions, loads, adds, removals, setters, array writes,
// selections, undo/redo, backups) records one Command after it succeeded
// and publishes it as one CommandRecorded event; the script log, undo
// labels, the app's log, Python subscribers and other instances all read
// that stream.
//
// Nesting: a call records through a Scope. Only the outermost scope on a
// thread records; calls nested in it (a function whose body loads, adds or
// calls others) record nothing, and the objects they add are the outer
// command's `created`. Per thread: a background job's call does not
// silence the changes made meanwhile on another thread.
//
// Unrecorded changes: a Scope that is never asked to record silences what
// runs inside it on its thread. Devices move objects through one (hundreds
// of poses a second) and record the result once, as one "set" command.
//
// Writes through numpy views: the bindings register each writable view
// they hand out (watch). The outermost scope, before its command runs,
// hashes (xxHash3) the watched arrays and records a "write" command for
// each that changed since it was handed out or last recorded; after the
// command, the arrays still viewed are hashed again, so what the command
// itself changed is not recorded twice: the arrays of the objects it acts
// on (recorder_touch.h); a change of another object's array (written on
// another thread while a job ran), and any change seen when a call failed,
// is recorded as a "write". A slot is watched while a view of it lives, and
// once more after the last one goes.
//
// Memory: commands stay in memory up to a limit (256 MiB by default);
// beyond it the oldest are spilled, as JSON lines, to a temporary file
// (removed with the scene), until half the limit is in memory. commands()
// reads them back, so the log stays complete; the file grows with the
// session.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "openflipper/core/command.h"

namespace of {

class Scene;

struct CommandRecorded {
    static constexpr const char* kName = "CommandRecorded";
    std::shared_ptr<const Command> command;
};

class Recorder {
public:
    explicit Recorder(Scene& scene);
    ~Recorder();
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    class Scope {
    public:
        explicit Scope(Recorder& r);  // the outermost records the pending view writes first
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;
        bool outermost() const { return outermost_; }
        Recorder& recorder() const { return recorder_; }
        const std::vector<ObjectId>& created() const { return created_; }
        // Records c (with the objects created in this scope) if this is the outermost scope; returns it, or null.
        std::shared_ptr<const Command> record(Command c);

    private:
        friend class Recorder;
        Recorder& recorder_;
        bool outermost_;
        std::vector<ObjectId> created_;
        std::vector<ObjectId> backups_;  // objects that got an undo step in this scope
    };

    // Called by the scene: an object added, an undo step pushed (in the current thread's scope, if any).
    void note_created(ObjectId id);
    void note_backup(ObjectId id);

    // Every command still held (spilled ones read back), in order.
    std::vector<std::shared_ptr<const Command>> commands() const;
    size_t size() const;               // commands held, spilled included
    uint64_t last_seq() const;
    void clear();                      // drops every command; sequence numbers go on

    void set_memory_limit(size_t bytes);
    size_t memory_limit() const;
    size_t memory() const;             // bytes of the commands in memory
    size_t spilled() const;            // commands in the spill file
    std::string spill_path() const;    // "" until the first spill

    // A watch on one of obj's arrays (a slot of its type's `arrays` hook),
    // for as long as the returned token lives (the numpy view's owner holds it).
    std::shared_ptr<void> watch(const std::shared_ptr<DataObject>& obj, const std::string& slot);
    // Records a "write" for each watched array that changed (the outermost scope does this first).
    void flush_writes();
    // The last command recorded by this recorder on the calling thread (replay maps the objects it created).
    std::shared_ptr<const Command> last_recorded_here() const;

    struct Watches;  // the watched arrays, shared with the views' tokens

private:
    std::shared_ptr<const Command> append(Command c);  // seq, memory bound, event
    void spill_locked();                                // mutex_ held
    void rebaseline();

    Scene& scene_;
    mutable std::mutex mutex_;
    uint64_t seq_ = 0;
    std::deque<std::shared_ptr<const Command>> memory_;
    size_t memory_bytes_ = 0;
    size_t limit_ = size_t(256) << 20;
    size_t spilled_ = 0;
    std::string spill_path_;
    int spill_fd_ = -1;
    std::shared_ptr<Watches> watches_;
};

}  // namespace of

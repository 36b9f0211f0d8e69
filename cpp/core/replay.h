#pragma once
// Replayer: runs recorded commands on a scene by interpreting them: each
// op goes through the Scene's own call (load, add with the type's decode
// hook, set_property, set_array, announce, undo...) and "call" through the
// receiving FunctionRegistry, whose specs check the arguments again. No
// text is ever run.
//
// Objects: the ids in a log are the recording scene's. A replay maps each
// object a command created to the object its replay creates, so a log
// replays into a scene that already holds objects, and never touches
// those: a command that names an object this replay did not create is
// refused (InvalidInput) before it changes anything, unless the caller
// paired it first (bind: the network pairs the objects instances share).
#include <map>

#include "openflipper/core/command.h"

namespace of {

class Scene;

class Replayer {
public:
    explicit Replayer(Scene& scene) : scene_(scene) {}

    // Runs one command; throws what the call throws (FileFormatError,
    // InvalidInput, IndexOutOfRange...), with the scene as that call leaves it.
    void run(const Command& c);
    // The scene's id of a recorded object (InvalidInput if this replay did not create it).
    ObjectId map(ObjectId recorded) const;
    const std::map<ObjectId, ObjectId>& mapping() const { return ids_; }
    // Lets commands name `local`, an object this scene holds, as `recorded` (InvalidInput if it holds none).
    void bind(ObjectId recorded, ObjectId local);

private:
    Value mapped(const Value& v) const;
    Args mapped(const Args& a) const;

    Scene& scene_;
    std::map<ObjectId, ObjectId> ids_;  // recorded -> this scene's
};

}  // namespace of

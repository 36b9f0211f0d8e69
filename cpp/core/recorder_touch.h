#pragma once
// The scene tells its recorder which objects a call changes: Scene::updated
// notes each object announced while a recording scope is open on this
// thread, so when the scope's command is recorded, array changes of those
// objects are taken as the command's own, and changes of other objects
// (written through views on another thread meanwhile) are recorded as
// "write" commands instead of being lost (recorder.h).
#include "openflipper/core/data_object.h"

namespace of {

class Recorder;

void note_touched_here(const Recorder& recorder, ObjectId id);

}  // namespace of

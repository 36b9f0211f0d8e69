#pragma once
// The data lock of an object: the lock of its data together with its
// versions. Held shared by readers that need both to agree (GPU uploads,
// BVH builds, a job's copy of its input); exclusive only while data is
// exchanged and its versions bumped (a job's result swapped in, undo,
// redo), which waits for nothing else. So a render or a pick during a
// background job sees the object before or after the swap, never half of
// it, and never new data under old versions.
//
// The locks live in a table beside the objects, made on first use and
// dropped when the object leaves its scene; a holder keeps its lock alive.
#include <memory>
#include <shared_mutex>

namespace of {

class DataObject;

std::shared_ptr<std::shared_mutex> data_lock(const DataObject& obj);
// Drops obj's entry (Scene::remove, ~Scene); holders keep theirs.
void forget_data_lock(const DataObject& obj);

}  // namespace of

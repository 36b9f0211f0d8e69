#pragma once
// Bytes and content hash (xxHash3) of an object's writable array slot: how
// the recorder sees writes through numpy views and how a job sees edits
// made while it ran.
#include <cstddef>
#include <cstdint>

#include "openflipper/core/type_registry.h"

namespace of {

size_t slot_bytes(const ArraySlot& s);
// Of the slot's shape, dtype and bytes.
uint64_t slot_hash(const ArraySlot& s);

}  // namespace of

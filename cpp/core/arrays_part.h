#pragma once
// ArraysPart: for undo, copies of the writable arrays of an object (its
// type's `arrays` hook in the type table) that a change of one kind alters,
// such as the selection masks a selection function changes. It works for
// every registered type, a third party's included, and saves only those
// arrays: a selection step on a large mesh keeps its masks, not a clone
// (BackupStore::apply uses it for changes of kind Selection).
// Restoring goes through the type's assign_array hook, which copies in
// place where the shape is unchanged, so numpy views stay valid.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "openflipper/core/array.h"
#include "openflipper/core/data_object.h"
#include "openflipper/core/update_type.h"

namespace of {

struct ArraysPart : DataPart {
    std::vector<std::pair<std::string, NdArray>> arrays;  // by slot name
    size_t bytes() const override;
};

// Copies of obj's arrays whose update lies within `update` (all of its
// kinds); nullptr when its type has no such arrays or no arrays and
// assign_array hooks.
std::unique_ptr<ArraysPart> save_arrays_part(DataObject& obj, UpdateType update);

// Copies src's arrays of that kind into obj's (same type) in place; false,
// with obj unchanged, when their shapes differ (or the type has none).
bool assign_arrays(DataObject& obj, const DataObject& src, UpdateType update);

// Exchanges the saved arrays with obj's current ones (undo and redo in one).
// Throws InvalidInput, with obj unchanged, when the type refuses one (the
// object no longer has that shape: changed outside undo).
void swap_arrays_part(DataObject& obj, ArraysPart& part);

}  // namespace of

#include "openflipper/core/array_slot_hash.h"

#include <xxhash.h>

namespace of {

size_t slot_bytes(const ArraySlot& s) {
    size_t n = dtype_size(s.dtype);
    for (int64_t d : s.shape) n *= size_t(d);
    return n;
}

uint64_t slot_hash(const ArraySlot& s) {
    uint64_t seed = XXH3_64bits(s.shape.data(), s.shape.size() * sizeof(int64_t)) ^ uint64_t(s.dtype);
    size_t n = slot_bytes(s);
    return n && s.data ? XXH3_64bits_withSeed(s.data, n, seed) : seed;
}

}  // namespace of

#pragma once
// Guards against lying header counts: a reader reserves memory for a
// declared element count only when the bytes left in the file could hold
// that many elements; otherwise it reserves what the bytes could hold and
// lets parsing fail at the real end of the data.
#include <cstddef>
#include <cstdint>

namespace of::io {

// Elements worth reserving for `declared` elements of at least
// min_bytes_each bytes when bytes_left bytes remain.
inline size_t plausible_reserve(uint64_t declared, size_t bytes_left, size_t min_bytes_each) {
    const uint64_t fit = min_bytes_each ? bytes_left / min_bytes_each : bytes_left;
    return size_t(declared <= fit ? declared : fit);
}

// Whether `declared` elements of min_bytes_each bytes fit in bytes_left.
inline bool plausible_count(uint64_t declared, size_t bytes_left, size_t min_bytes_each) {
    return min_bytes_each == 0 || declared <= bytes_left / min_bytes_each;
}

}  // namespace of::io

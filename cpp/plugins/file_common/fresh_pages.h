#pragma once
// Fresh output memory for readers: a reader's big arrays are new, and are
// best on huge pages and faulted in by all threads (memory/huge_pages.h).
// reserve_fresh and resize_fresh do both for a vector's new storage;
// grow_points_fresh only advises.
#include <algorithm>
#include <cstddef>

#include "openflipper/memory/huge_pages.h"
#include "openflipper/types/parallel_chunks.h"
#include "openflipper/types/point_buffer.h"

namespace of::io {

// prefault_pages over [p, p + bytes) by all threads, a huge page at a
// time, so that the kernel's zeroing of fresh pages is shared too (one
// thread taking every fault costs more than the parse). Below two huge
// pages: nothing.
inline void prefault_in_parallel(const void* p, size_t bytes) {
    constexpr size_t kUnit = memory::kHugePage;
    if (bytes < 2 * kUnit) return;
    const char* c = static_cast<const char*>(p);
    detail::parallel_chunks(bytes / kUnit + 1, 1, 1, [&](size_t, size_t b, size_t e) {
        memory::prefault_pages(c + b * kUnit, std::min(bytes, e * kUnit) - std::min(bytes, b * kUnit));
    });
}

// v.reserve(n), the new storage on huge pages and faulted in by all threads.
template <class V>
void reserve_fresh(V& v, size_t n) {
    v.reserve(n);
    memory::advise_huge_pages(v.data(), n * sizeof(*v.data()));
    prefault_in_parallel(v.data(), n * sizeof(*v.data()));
}

// v sized n the same way (an IndexBuffer's new elements stay unset, a
// std::vector's are zeroed in memory already faulted in).
template <class V>
void resize_fresh(V& v, size_t n) {
    reserve_fresh(v, n);
    v.resize(n);
}

// points grown by n vertices, on huge pages and left unset (PointBuffer
// does not zero them): the reader writes every one. Not prefaulted: the
// parse's own first writes fault the points in with fewer faults than two
// threads prefaulting them would take.
inline void grow_points_fresh(PointBuffer& points, size_t n) {
    const size_t old = points.size() / 3;
    points.reserve(3 * (old + n));
    memory::advise_huge_pages(points.points().data() + old, n * sizeof(PointBuffer::Point));
    points.resize(3 * (old + n));
}

}  // namespace of::io

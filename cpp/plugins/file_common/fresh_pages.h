#pragma once
// Fresh output memory for readers: a reader's big arrays are new, and are
// best on huge pages and faulted in by all threads (huge_pages.h).
// reserve_fresh and resize_fresh do both for a vector's new storage;
// grow_points_fresh only advises.
#include <cstddef>

#include "openflipper/types/huge_pages.h"
#include "openflipper/types/point_buffer.h"

namespace of::io {

// v.reserve(n), the new storage on huge pages and faulted in by all
// threads, so that the kernel's zeroing of fresh pages is shared too (a
// 4 KiB fault at a time on one thread costs more than the parse).
template <class V>
void reserve_fresh(V& v, size_t n) {
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(*v.data()));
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
// does not zero them): the reader writes every one. Not prefaulted: two
// threads faulting the points in cost more faults than the parse's own
// first writes (4.5k against 2k for igea_loop.ply).
inline void grow_points_fresh(PointBuffer& points, size_t n) {
    const size_t old = points.size() / 3;
    points.reserve(3 * (old + n));
    advise_huge_pages(points.points().data() + old, n * sizeof(PointBuffer::Point));
    points.resize(3 * (old + n));
}

}  // namespace of::io

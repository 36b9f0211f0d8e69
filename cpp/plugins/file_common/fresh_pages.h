#pragma once
// Fresh output memory for readers: a reader's big arrays are new, and are
// best on huge pages and faulted in by all threads (huge_pages.h).
// reserve_fresh and resize_fresh do both for a vector's new storage;
// grow_points_fresh only advises.
#include <algorithm>
#include <cstddef>

#include "openflipper/types/huge_pages.h"
#include "openflipper/types/parallel_chunks.h"
#include "openflipper/types/point_buffer.h"

namespace of::io {

// v.reserve(n), the new storage on huge pages and faulted in by all
// threads, so that the kernel's zeroing of fresh pages is shared too (a
// 4 KiB fault at a time on one thread costs more than the parse).
template <class V>
void reserve_fresh(V& v, size_t n) {
    v.reserve(n);
    const char* p = reinterpret_cast<const char*>(v.data());
    const size_t bytes = n * sizeof(*v.data());
    advise_huge_pages(p, bytes);
    constexpr size_t kUnit = size_t(2) << 20;  // a huge page
    if (bytes < 2 * kUnit) return;
    detail::parallel_chunks(bytes / kUnit + 1, 1, 1, [&](size_t, size_t b, size_t e) {
        prefault_pages(p + b * kUnit, std::min(bytes, e * kUnit) - std::min(bytes, b * kUnit));
    });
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

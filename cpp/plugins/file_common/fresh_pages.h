#pragma once
// Fresh output memory for readers: a reader's big arrays are new, and
// faulting them in 4 KiB at a time costs more than filling them (30 MB on
// the 2-core dev VM: 14.7 ms with 4 KiB pages, 3.0 ms with huge pages).
// advise_huge_pages asks for transparent huge pages (madvise MADV_HUGEPAGE)
// before the first write; prefault_pages faults a range in now (the kernel
// zeroes it), so threads can share that work. Both act on the page-aligned
// interior only, are advice (errors are harmless) and are no-ops where the
// platform lacks them. reserve_fresh and resize_fresh do both for a
// vector's new storage; grow_points_fresh only advises.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "openflipper/types/parallel_chunks.h"
#include "openflipper/types/point_buffer.h"

namespace of::io {

namespace fresh_pages_detail {
// [p, p + bytes) shrunk to multiples of align; {0, 0} when nothing is left.
inline void aligned_interior(const void* p, size_t bytes, uintptr_t align, uintptr_t* b, uintptr_t* e) {
    *b = (uintptr_t(p) + align - 1) & ~(align - 1);
    *e = (uintptr_t(p) + bytes) & ~(align - 1);
    if (!p || *e <= *b) *b = *e = 0;
}
}  // namespace fresh_pages_detail

inline void advise_huge_pages([[maybe_unused]] const void* p, [[maybe_unused]] size_t bytes) {
#if defined(MADV_HUGEPAGE)
    uintptr_t b, e;
    fresh_pages_detail::aligned_interior(p, bytes, uintptr_t(2) << 20, &b, &e);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
}

inline void prefault_pages([[maybe_unused]] const void* p, [[maybe_unused]] size_t bytes) {
#if defined(MADV_POPULATE_WRITE)
    uintptr_t b, e;
    fresh_pages_detail::aligned_interior(p, bytes, uintptr_t(::sysconf(_SC_PAGESIZE)), &b, &e);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_POPULATE_WRITE);
#endif
}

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

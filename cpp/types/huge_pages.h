#pragma once
// Advice for big arrays about to be written for the first time.
// advise_huge_pages asks for transparent huge pages (madvise MADV_HUGEPAGE)
// before the first write: faulting fresh memory in 4 KiB at a time costs
// more than filling it (30 MB on the 2-core dev VM: 14.7 ms with 4 KiB
// pages, 3.0 ms with huge pages). prefault_pages faults a range in now (the
// kernel zeroes it), so that threads can share that work. Both act on the
// page-aligned interior only, are advice (errors are harmless) and are
// no-ops where the platform lacks them.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace huge_pages_detail {
// [p, p + bytes) shrunk to multiples of align; {0, 0} when nothing is left.
inline void aligned_interior(const void* p, size_t bytes, uintptr_t align, uintptr_t* b, uintptr_t* e) {
    *b = (uintptr_t(p) + align - 1) & ~(align - 1);
    *e = (uintptr_t(p) + bytes) & ~(align - 1);
    if (!p || *e <= *b) *b = *e = 0;
}
}  // namespace huge_pages_detail

inline void advise_huge_pages([[maybe_unused]] const void* p, [[maybe_unused]] size_t bytes) {
#if defined(MADV_HUGEPAGE)
    uintptr_t b, e;
    huge_pages_detail::aligned_interior(p, bytes, uintptr_t(2) << 20, &b, &e);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
}

inline void prefault_pages([[maybe_unused]] const void* p, [[maybe_unused]] size_t bytes) {
#if defined(MADV_POPULATE_WRITE)
    uintptr_t b, e;
    huge_pages_detail::aligned_interior(p, bytes, uintptr_t(::sysconf(_SC_PAGESIZE)), &b, &e);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_POPULATE_WRITE);
#endif
}

// prefault_pages over [p, p + bytes) by all threads, a huge page at a
// time, so that the kernel's zeroing is shared too (a fault at a time on
// one thread costs more than a reader's parse). Below two huge pages: nothing.
inline void prefault_in_parallel(const void* p, size_t bytes) {
    constexpr size_t kUnit = size_t(2) << 20;
    if (bytes < 2 * kUnit) return;
    const char* c = static_cast<const char*>(p);
    detail::parallel_chunks(bytes / kUnit + 1, 1, 1, [&](size_t, size_t b, size_t e) {
        prefault_pages(c + b * kUnit, std::min(bytes, e * kUnit) - std::min(bytes, b * kUnit));
    });
}

}  // namespace of

#pragma once
// Advice for big arrays about to be written for the first time.
// advise_huge_pages asks for transparent huge pages (madvise MADV_HUGEPAGE)
// before the first write: faulting fresh memory in 4 KiB at a time costs
// more than filling it. prefault_pages faults a range in now (the kernel
// zeroes it), so that threads can share that work. Both act on the
// page-aligned interior only, are advice (errors are harmless) and are
// no-ops where the platform lacks them.
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace of::memory {

inline constexpr size_t kHugePage = size_t(2) << 20;

namespace detail {
// [p, p + bytes) shrunk to multiples of align; {0, 0} when nothing is left.
inline void aligned_interior(const void* p, size_t bytes, uintptr_t align, uintptr_t* b, uintptr_t* e) {
    *b = (uintptr_t(p) + align - 1) & ~(align - 1);
    *e = (uintptr_t(p) + bytes) & ~(align - 1);
    if (!p || *e <= *b) *b = *e = 0;
}
}  // namespace detail

inline void advise_huge_pages([[maybe_unused]] const void* p, [[maybe_unused]] size_t bytes) {
#if defined(MADV_HUGEPAGE)
    uintptr_t b, e;
    detail::aligned_interior(p, bytes, kHugePage, &b, &e);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
}

inline void prefault_pages([[maybe_unused]] const void* p, [[maybe_unused]] size_t bytes) {
#if defined(MADV_POPULATE_WRITE)
    uintptr_t b, e;
    detail::aligned_interior(p, bytes, uintptr_t(::sysconf(_SC_PAGESIZE)), &b, &e);
    if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_POPULATE_WRITE);
#endif
}

}  // namespace of::memory

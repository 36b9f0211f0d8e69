#pragma once
// Big array blocks kept for reuse. A reader's arrays are new memory on
// every load, and the kernel zeroes every fresh page it maps, a cost of the
// order of the parse itself (bench/bench_io.py). glibc keeps a freed block
// only while its heap top stays under twice its mmap threshold, which one
// big buffer may do and a load's several arrays do not. So blocks of
// kMinBytes and more are mapped here, on 2 MiB boundaries (transparent huge
// pages), and a freed one is kept for the next request it fits (the
// smallest that fits, its surplus unmapped), up to kKeptBytes in all; the
// oldest go back first.
#include <cstddef>

namespace of::memory::recycled_blocks {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kEnabled = false;  // AddressSanitizer checks heap blocks, not mapped ones
#elif defined(__has_feature)
inline constexpr bool kEnabled = !__has_feature(address_sanitizer);
#else
inline constexpr bool kEnabled = true;
#endif
inline constexpr size_t kMinBytes = size_t(2) << 20;  // blocks are whole huge pages: at most half of one unused
inline constexpr size_t kKeptBytes = size_t(128) << 20;  // a 1M-triangle load's arrays and the STL weld's scratch

// A block of at least bytes (>= kMinBytes); throws std::bad_alloc.
void* take(size_t bytes);
// Returns a block from take(bytes), with the same bytes.
void give_back(void* p, size_t bytes) noexcept;
// Bytes kept for reuse now (for tests).
size_t kept_bytes() noexcept;
// Unmaps every kept block.
void release_all() noexcept;

}  // namespace of::memory::recycled_blocks

#include "openflipper/memory/recycled_blocks.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <vector>

#if defined(__linux__)
#include <pthread.h>
#include <sys/mman.h>
#endif

namespace of::memory::recycled_blocks {

namespace {

constexpr size_t kAlign = size_t(2) << 20;  // a transparent huge page

size_t block_size(size_t bytes) { return (bytes + kAlign - 1) & ~(kAlign - 1); }

#if defined(__linux__)
void* map_block(size_t size) {
    // Over-map by one alignment unit and trim both ends to a 2 MiB boundary.
    void* raw = ::mmap(nullptr, size + kAlign, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const uintptr_t begin = uintptr_t(raw), aligned = (begin + kAlign - 1) & ~(kAlign - 1);
    if (aligned > begin) ::munmap(raw, aligned - begin);
    if (const size_t tail = begin + size + kAlign - (aligned + size)) ::munmap(reinterpret_cast<void*>(aligned + size), tail);
#if defined(MADV_HUGEPAGE)
    ::madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
#endif
    return reinterpret_cast<void*>(aligned);
}
void unmap_block(void* p, size_t size) { ::munmap(p, size); }
#else
void* map_block(size_t size) {
    void* p = std::aligned_alloc(kAlign, size);
    if (!p) throw std::bad_alloc();
    return p;
}
void unmap_block(void* p, size_t) { std::free(p); }
#endif

struct Block {
    void* p;
    size_t size;
};

// The kept blocks, oldest first. Never destroyed: arrays may be freed while
// static objects are torn down at exit.
struct Kept;
Kept& kept();

struct Kept {
    // At most kKeptBytes in blocks of kAlign or more, and one just given back:
    // give_back's push_back never allocates (it is noexcept).
    Kept() {
        blocks.reserve(kKeptBytes / kAlign + 1);
#if defined(__linux__)
        // A fork while another thread holds the lock would leave the child's copy locked for good.
        ::pthread_atfork([] { kept().mutex.lock(); }, [] { kept().mutex.unlock(); }, [] { kept().mutex.unlock(); });
#endif
    }
    std::mutex mutex;
    std::vector<Block> blocks;
    size_t bytes = 0;
};
Kept& kept() {
    static Kept* k = new Kept;
    return *k;
}

}  // namespace

void* take(size_t bytes) {
    const size_t size = block_size(bytes);
    {
        Kept& k = kept();
        std::lock_guard lock(k.mutex);
        size_t best = k.blocks.size();
        for (size_t i = 0; i < k.blocks.size(); ++i)
            if (k.blocks[i].size >= size && (best == k.blocks.size() || k.blocks[i].size < k.blocks[best].size)) best = i;
        if (best < k.blocks.size()) {
            const Block b = k.blocks[best];
            k.blocks.erase(k.blocks.begin() + std::ptrdiff_t(best));
            k.bytes -= b.size;
#if defined(__linux__)
            // The block handed out is exactly `size`, so give_back can tell its size from `bytes`.
            if (b.size > size) unmap_block(static_cast<char*>(b.p) + size, b.size - size);
            return b.p;
#else
            if (b.size == size) return b.p;
            unmap_block(b.p, b.size);
#endif
        }
    }
    return map_block(size);
}

void give_back(void* p, size_t bytes) noexcept {
    if (!p) return;
    const size_t size = block_size(bytes);
    if (size > kKeptBytes) return unmap_block(p, size);
    Kept& k = kept();
    std::lock_guard lock(k.mutex);
    k.blocks.push_back({p, size});
    k.bytes += size;
    size_t drop = 0;  // the oldest, until the rest fit
    for (; k.bytes > kKeptBytes; ++drop) {
        k.bytes -= k.blocks[drop].size;
        unmap_block(k.blocks[drop].p, k.blocks[drop].size);
    }
    k.blocks.erase(k.blocks.begin(), k.blocks.begin() + std::ptrdiff_t(drop));
}

size_t kept_bytes() noexcept {
    Kept& k = kept();
    std::lock_guard lock(k.mutex);
    return k.bytes;
}

void release_all() noexcept {
    Kept& k = kept();
    std::lock_guard lock(k.mutex);
    for (const Block& b : k.blocks) unmap_block(b.p, b.size);
    k.blocks.clear();
    k.bytes = 0;
}

}  // namespace of::memory::recycled_blocks

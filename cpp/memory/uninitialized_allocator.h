#pragma once
// UninitializedAllocator: the allocator of big arrays that are sized first
// and then written element by element (a reader's face arrays, the STL
// weld's scratch, the build's corner topology).
// - resize(n) leaves new elements default-initialized, which for integers
//   means unset: zeroing them first would be a serial pass over the whole
//   array before the (parallel) pass that writes every element anyway.
//   Only for arrays whose every element is written before it is read.
// - Blocks of recycled_blocks::kMinBytes and more come from recycled_blocks,
//   so the next load finds its pages mapped (AddressSanitizer builds keep
//   every block on the heap, where it is checked).
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "openflipper/memory/recycled_blocks.h"

namespace of::memory {

template <class T>
struct UninitializedAllocator {
    using value_type = T;
    UninitializedAllocator() = default;
    template <class U>
    explicit UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}

    T* allocate(size_t n) {
        if (n > size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
        if (recycled(n)) return static_cast<T*>(recycled_blocks::take(n * sizeof(T)));
        return std::allocator<T>().allocate(n);
    }
    void deallocate(T* p, size_t n) noexcept {
        if (recycled(n))
            recycled_blocks::give_back(p, n * sizeof(T));
        else
            std::allocator<T>().deallocate(p, n);
    }
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    friend bool operator==(const UninitializedAllocator&, const UninitializedAllocator&) { return true; }

private:
    static bool recycled(size_t n) { return recycled_blocks::kEnabled && n * sizeof(T) >= recycled_blocks::kMinBytes; }
};

// A vector whose resize leaves new elements unset (see above).
template <class T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

}  // namespace of::memory

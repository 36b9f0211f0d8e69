#pragma once
// ArrayAllocator: the allocator of big arrays that readers fill (the face
// arrays of MeshArrays, the STL weld's scratch).
// - resize(n) leaves new elements default-initialized (unset, for
//   integers): readers size an array and then write every element, and
//   zeroing it first is a serial pass over 17 MB at 1M faces, as long as
//   the parse itself.
// - Blocks of recycled_blocks::kMinBytes and more are recycled, so the next
//   load finds its pages warm (AddressSanitizer builds keep every block on
//   the heap, where it is checked).
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

#include "openflipper/types/recycled_blocks.h"

namespace of {

template <class T>
struct ArrayAllocator {
    using value_type = T;
    ArrayAllocator() = default;
    template <class U>
    explicit ArrayAllocator(const ArrayAllocator<U>&) noexcept {}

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
    friend bool operator==(const ArrayAllocator&, const ArrayAllocator&) { return true; }

private:
    static bool recycled(size_t n) { return recycled_blocks::kEnabled && n * sizeof(T) >= recycled_blocks::kMinBytes; }
};

}  // namespace of

#include "openflipper/plugins/file_stl/stl_weld.h"

#include <algorithm>
#include <cstring>
#include <vector>
#include <stdexcept>
#include <type_traits>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/memory/uninitialized_allocator.h"
#include "openflipper/plugins/file_common/fresh_pages.h"
#include "openflipper/types/parallel_chunks.h"

// The weld in four passes, each parallel, with a result that does not
// depend on the thread count: one table over all corners misses the cache
// on nearly every lookup (a 1M-triangle mesh: ~540k points, tables of
// 8+ MB), so the corners are split by hash into kParts partitions whose
// tables fit the L2 cache (more partitions scatter step 1's writes to
// more places at once).
//  1. per chunk of corners: each corner's partition, and the chunk's
//     corners copied into its own range of `keys` grouped by partition
//     (in corner order within a group);
//  2. per partition: its groups of all chunks in chunk order, i.e. its
//     corners in corner order, through its own table: a local id per corner
//     (first seen, first numbered) and how many new points each chunk's
//     group brought;
//  3. per chunk: the chunk's corners in order again; a corner that brings a
//     new local id is a new point, numbered after the new points of the
//     chunks before (counted in 2), which is the serial first-seen order;
//  4. per chunk: each corner's index from its partition's local id, and
//     whether a facet of the chunk uses a point twice (chunks are whole
//     facets, so that the mesh build need not look again).
namespace of::io {

namespace {

constexpr size_t kPartBits = 6, kParts = size_t(1) << kPartBits;
constexpr size_t kMinChunk = size_t(1) << 16;  // corners: a chunk's part of an STL file (~1 MB) stays in L2
constexpr size_t kMaxPoints = UINT32_MAX;  // indices are 32-bit

// A corner's coordinates as bit patterns, -0 made +0 (v + 0 does that and
// leaves everything else, NaNs compare by their bits).
template <class T>
struct Key {
    using U = std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>;
    U b[3];

    static Key of(const T* v) {
        Key k;
        for (int i = 0; i < 3; ++i) {
            const T x = v[i] + T(0);
            std::memcpy(&k.b[i], &x, sizeof(T));
        }
        return k;
    }
    T value(int i) const {
        T x;
        std::memcpy(&x, &b[i], sizeof(T));
        return x;
    }
    bool operator==(const Key& o) const { return b[0] == o.b[0] && b[1] == o.b[1] && b[2] == o.b[2]; }
    // Two multiplies for floats (x and y as one word): the first pass hashes
    // every corner while it reads the file and has time for little more.
    // The partition and the slot come from the well mixed high bits.
    uint64_t hash() const {
        if constexpr (sizeof(T) == 4) {
            return ((uint64_t(b[0]) | uint64_t(b[1]) << 32) * 0x9E3779B97F4A7C15ull ^ b[2]) * 0xC2B2AE3D27D4EB4Full;
        } else {
            return ((b[0] * 0x9E3779B97F4A7C15ull ^ b[1]) * 0xC2B2AE3D27D4EB4Full ^ b[2]) * 0x165667B19E3779F9ull;
        }
    }
    size_t part() const { return size_t(hash() >> (64 - kPartBits)); }
    size_t slot() const { return size_t(hash() >> 20); }  // below the partition bits
};

[[noreturn]] void too_many() { throw std::length_error("STL weld: more than 2^32 - 1 distinct points"); }

// Storage that is written before it is read: sized without a zero fill,
// its big blocks recycled on huge pages.
template <class T>
memory::UninitializedVector<T> scratch(size_t n) {
    memory::UninitializedVector<T> v;
    v.resize(n);
    return v;
}

// A partition's open-addressing table, the key stored in the slot so a
// probe touches one cache line; grows to stay at most half full. One table
// serves a task's partitions in turn without being cleared: a slot holds
// base + local id, and the slots of earlier partitions (below base) read
// as empty.
template <class T>
class PartTable {
public:
    // Empties the table for a partition of `corners` corners.
    void reset(size_t corners) {
        keys_.clear();
        keys_.reserve(corners / 4 + 4);
        size_t cap = slots_.empty() ? 16 : slots_.size();
        while (cap < corners / 3) cap <<= 1;  // closed meshes: ~6 corners per point
        if (cap > slots_.size()) slots_.assign(cap, Slot{{}, 0});
    }
    // k's local id, a new one (= keys().size() before) when k is new.
    uint32_t id(const Key<T>& k) {
        Slot& s = find(k);
        if (s.id >= base_) return s.id - base_;
        if (size_t(base_) + keys_.size() >= kMaxPoints) too_many();
        s = Slot{k, base_ + uint32_t(keys_.size())};
        keys_.push_back(k);
        if (2 * keys_.size() > slots_.size()) grow();
        return uint32_t(keys_.size() - 1);
    }
    const std::vector<Key<T>>& keys() const { return keys_; }
    // The partition's points by local id; call reset next.
    std::vector<Key<T>> take_keys() {
        base_ += uint32_t(keys_.size());
        return std::move(keys_);
    }

private:
    struct Slot {
        Key<T> k;
        uint32_t id;
    };
    Slot& find(const Key<T>& k) {
        const size_t mask = slots_.size() - 1;
        for (size_t i = k.slot() & mask;; i = (i + 1) & mask) {
            Slot& s = slots_[i];
            if (s.id < base_ || s.k == k) return s;
        }
    }
    void grow() {
        slots_.assign(2 * slots_.size(), Slot{{}, 0});
        for (size_t i = 0; i < keys_.size(); ++i) find(keys_[i]) = Slot{keys_[i], base_ + uint32_t(i)};
    }
    std::vector<Slot> slots_;
    std::vector<Key<T>> keys_;  // by local id
    uint32_t base_ = 1;         // 0 in a slot: never used
};

// src: the corners (see DoubleCorners).
template <class T, class Src>
bool weld(size_t n, const Src& src, PointBuffer& points, IndexBuffer& indices) {
    if (n == 0) return false;
    const size_t chunks = detail::chunk_count(n, kMinChunk, 16);
    auto begin = [&](size_t c) { return c == chunks ? n : 3 * (n / 3 * c / chunks); };  // whole facets
    auto each_chunk = [&](auto&& fn) {  // fn(c, b, e) on chunk c = [b, e) of the corners
        detail::parallel_chunks(chunks, 1, chunks, [&](size_t c, size_t, size_t) { fn(c, begin(c), begin(c + 1)); });
    };
    // at[c * kParts + p]: where chunk c's group of partition p starts in keys; count[...]: its size.
    std::vector<size_t> at(chunks * kParts);
    std::vector<uint32_t> count(chunks * kParts, 0), fresh(chunks * kParts, 0);
    auto part = scratch<uint8_t>(n);
    auto keys = scratch<Key<T>>(n);
    auto lid = scratch<uint32_t>(n);

    each_chunk([&](size_t c, size_t b, size_t e) {  // 1
        uint32_t* cnt = &count[c * kParts];
        src.visit(b, e, [&](size_t i, const T* v) {
            const size_t p = Key<T>::of(v).part();
            part[i] = uint8_t(p);
            ++cnt[p];
        });
        size_t* a = &at[c * kParts];
        for (size_t p = 0, s = b; p < kParts; ++p) a[p] = s, s += cnt[p];
        std::vector<size_t> w(a, a + kParts);
        src.visit(b, e, [&](size_t i, const T* v) { keys[w[part[i]]++] = Key<T>::of(v); });
        memory::prefault_pages(&lid[b], (e - b) * sizeof(uint32_t));  // written by all partitions in 2
    });

    std::vector<std::vector<Key<T>>> unique(kParts);
    detail::parallel_chunks(kParts, std::max<size_t>(1, kParts * kMinChunk / n), 4, [&](size_t, size_t pb, size_t pe) {
        PartTable<T> table;
        for (size_t p = pb; p < pe; ++p) {  // 2
            size_t total = 0;
            for (size_t c = 0; c < chunks; ++c) total += count[c * kParts + p];
            table.reset(total);
            for (size_t c = 0; c < chunks; ++c) {
                const size_t before = table.keys().size(), a = at[c * kParts + p], m = count[c * kParts + p];
                for (size_t r = a; r < a + m; ++r) lid[r] = table.id(keys[r]);
                fresh[c * kParts + p] = uint32_t(table.keys().size() - before);
            }
            unique[p] = table.take_keys();
        }
    });
    decltype(keys)().swap(keys);  // freed before the points are made

    // first[p]: partition p's first point in the global numbering of 3 (gid);
    // chunk_first[c]: the first new point of chunk c; next[c * kParts + p]:
    // partition p's local ids that chunk c brings start here.
    std::vector<size_t> first(kParts + 1, 0), chunk_first(chunks + 1, 0);
    std::vector<uint32_t> next(chunks * kParts);
    for (size_t p = 0; p < kParts; ++p) {
        first[p + 1] = first[p] + unique[p].size();
        uint32_t s = 0;
        for (size_t c = 0; c < chunks; ++c) next[c * kParts + p] = s, s += fresh[c * kParts + p];
    }
    for (size_t c = 0; c < chunks; ++c) {
        size_t s = 0;
        for (size_t p = 0; p < kParts; ++p) s += fresh[c * kParts + p];
        chunk_first[c + 1] = chunk_first[c] + s;
    }
    const size_t total = first[kParts];
    if (total > kMaxPoints) too_many();

    auto gid = scratch<uint32_t>(total);  // by first[p] + local id
    const size_t p0 = points.size() / 3;
    grow_points_fresh(points, total);
    PointBuffer::Point* out = points.points().data() + p0;
    each_chunk([&](size_t c, size_t b, size_t e) {  // 3
        size_t r[kParts];
        uint32_t nx[kParts];
        std::copy_n(&at[c * kParts], kParts, r);
        std::copy_n(&next[c * kParts], kParts, nx);
        size_t g = chunk_first[c];
        for (size_t i = b; i < e; ++i) {
            const size_t p = part[i];
            const uint32_t l = lid[r[p]++];
            if (l != nx[p]) continue;
            ++nx[p];
            gid[first[p] + l] = uint32_t(g);
            const Key<T>& k = unique[p][l];
            out[g++] = PointBuffer::Point(double(k.value(0)), double(k.value(1)), double(k.value(2)));
        }
    });

    const size_t i0 = indices.size();
    resize_fresh(indices, i0 + n);
    uint32_t* idx = indices.data() + i0;
    std::vector<char> repeats(chunks, 0);
    each_chunk([&](size_t c, size_t b, size_t e) {  // 4
        size_t r[kParts];
        std::copy_n(&at[c * kParts], kParts, r);
        for (size_t i = b; i < e; ++i) {
            const size_t p = part[i];
            idx[i] = gid[first[p] + lid[r[p]++]];
        }
        bool same = false;
        for (size_t i = b; i + 3 <= e; i += 3) same |= idx[i] == idx[i + 1] || idx[i + 1] == idx[i + 2] || idx[i] == idx[i + 2];
        repeats[c] = same;
    });
    return std::find(repeats.begin(), repeats.end(), 1) != repeats.end();
}

// Corner sources for weld: visit(b, e, fn) calls fn(i, xyz) for the
// corners i in [b, e) in order (a running pointer: indexing by i / 3 costs
// several times the reads on the 2-core dev VM).
struct DoubleCorners {
    const double* p;
    template <class Fn>
    void visit(size_t b, size_t e, Fn&& fn) const {
        for (size_t i = b; i < e; ++i) fn(i, p + 3 * i);
    }
};

struct BinaryFacetCorners {
    const char* facets;
    template <class Fn>
    void visit(size_t b, size_t e, Fn&& fn) const {
        size_t i = b;
        auto corner = [&] {
            const char* c = facets + 50 * (i / 3) + 12 + 12 * (i % 3);
            float v[3];
            for (int j = 0; j < 3; ++j) v[j] = load_value<float>(c + 4 * j, false);
            fn(i++, v);
        };
        while (i < e && i % 3) corner();
        for (const char* f = facets + 50 * (i / 3); i + 3 <= e; f += 50)  // whole facets
            for (int k = 0; k < 3; ++k) {
                float v[3];
                for (int j = 0; j < 3; ++j) v[j] = load_value<float>(f + 12 + 12 * k + 4 * j, false);
                fn(i++, v);
            }
        while (i < e) corner();
    }
};

}  // namespace

bool weld_corners(const double* corners, size_t n, PointBuffer& points, IndexBuffer& indices) {
    return weld<double>(n, DoubleCorners{corners}, points, indices);
}

bool weld_binary_facets(const char* facets, size_t n, PointBuffer& points, IndexBuffer& indices) {
    return weld<float>(3 * n, BinaryFacetCorners{facets}, points, indices);
}

}  // namespace of::io

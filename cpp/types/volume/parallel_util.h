#pragma once
// Small parallel building blocks of the volume kernels (TBB, the project's
// one parallel runtime): loops over index ranges, exclusive scans, and
// bucketing items by a vertex key, all with results independent of the
// thread count.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "openflipper/types/parallel_chunks.h"
#include "openflipper/types/volume/volume_topology.h"

namespace of::volume::detail {

// fn(i) for i in [0, n), in parallel for large n.
template <class Fn>
void parallel_for_each(size_t n, Fn&& fn, size_t grain = 4096) {
    if (n < grain) {
        for (size_t i = 0; i < n; ++i) fn(i);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) fn(i);
    });
}

// out[i] = value(0) + ... + value(i - 1) for i in [0, n]; returns the total.
// value(i) is called twice per i (counting pass, writing pass).
template <class Value>
int64_t exclusive_scan(size_t n, Value&& value, IndexArray& out) {
    out.resize(n + 1);
    const size_t chunks = of::detail::chunk_count(n, 1 << 16, 1);
    std::vector<int64_t> sums(chunks + 1, 0);
    of::detail::parallel_chunks(n, 1 << 16, 1, [&](size_t c, size_t b, size_t e) {
        int64_t s = 0;
        for (size_t i = b; i < e; ++i) s += value(i);
        sums[c + 1] = s;
    });
    for (size_t c = 0; c < chunks; ++c) sums[c + 1] += sums[c];
    of::detail::parallel_chunks(n, 1 << 16, 1, [&](size_t c, size_t b, size_t e) {
        int64_t s = sums[c];
        for (size_t i = b; i < e; ++i) out[i] = int32_t(s), s += value(i);
    });
    out[n] = int32_t(sums[chunks]);
    return sums[chunks];
}

// Items 0..n-1 grouped by key(i) in [0, n_keys): out[start[k] ..
// start[k + 1]) holds make(i) for the items of key k, in ascending i. A
// counting sort in chunks, each with its own counters (no atomics, no sort
// per key: a chunk's items land in order after the lower chunks' ones).
// Moving make(i) rather than i lets a pass over a key's items read them in
// a row instead of jumping through the input.
template <class T, class Key, class Make>
void bucket_values(size_t n, size_t n_keys, Key&& key, Make&& make, IndexArray& start, std::vector<T, memory::UninitializedAllocator<T>>& out) {
    // At most 2 counters per item in all (meshes with few items per key get fewer chunks).
    const size_t chunks = std::max<size_t>(1, std::min(of::detail::chunk_count(n, 1 << 15, 2), 2 * n / std::max<size_t>(n_keys, 1)));
    const auto chunk_of = [&](size_t c) { return std::pair{n * c / chunks, n * (c + 1) / chunks}; };
    // counts[k * chunks + c]: items of key k in chunk c (key-major, so the scan below is one pass).
    std::vector<int32_t> counts(n_keys * chunks, 0);
    parallel_for_each(chunks, [&](size_t c) {
        const auto [b, e] = chunk_of(c);
        for (size_t i = b; i < e; ++i) ++counts[size_t(key(i)) * chunks + c];
    }, 1);
    start.resize(n_keys + 1);
    int32_t at = 0;
    for (size_t k = 0; k < n_keys; ++k) {
        start[k] = at;
        for (size_t c = 0; c < chunks; ++c) {
            const int32_t m = counts[k * chunks + c];
            counts[k * chunks + c] = at;
            at += m;
        }
    }
    start[n_keys] = at;
    out.resize(n);
    parallel_for_each(chunks, [&](size_t c) {
        const auto [b, e] = chunk_of(c);
        for (size_t i = b; i < e; ++i) out[size_t(counts[size_t(key(i)) * chunks + c]++)] = make(i);
    }, 1);
}

// The items themselves, grouped by key.
template <class Key>
void bucket_by_key(size_t n, size_t n_keys, Key&& key, IndexArray& start, IndexArray& items) {
    bucket_values(n, n_keys, key, [](size_t i) { return int32_t(i); }, start, items);
}

}  // namespace of::volume::detail

#pragma once
// Small parallel building blocks of the volume kernels (TBB, the project's
// one parallel runtime): loops over index ranges, exclusive scans, and
// bucketing items by a vertex key, all with results independent of the
// thread count.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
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

// Items 0..n-1 grouped by key(i) in [0, n_keys): items of key k are
// items[start[k] .. start[k + 1]), in ascending order.
template <class Key>
void bucket_by_key(size_t n, size_t n_keys, Key&& key, IndexArray& start, IndexArray& items) {
    std::vector<int32_t> count(n_keys + 1, 0);
    parallel_for_each(n, [&](size_t i) {
        std::atomic_ref<int32_t>(count[size_t(key(i))]).fetch_add(1, std::memory_order_relaxed);
    });
    start.resize(n_keys + 1);
    int32_t s = 0;
    for (size_t k = 0; k < n_keys; ++k) start[k] = s, s += count[k];
    start[n_keys] = s;
    for (size_t k = 0; k < n_keys; ++k) count[k] = start[k];
    items.resize(n);
    parallel_for_each(n, [&](size_t i) {
        const int32_t pos = std::atomic_ref<int32_t>(count[size_t(key(i))]).fetch_add(1, std::memory_order_relaxed);
        items[size_t(pos)] = int32_t(i);
    });
    parallel_for_each(
        n_keys, [&](size_t k) { std::sort(items.begin() + start[k], items.begin() + start[k + 1]); }, 1024);
}

}  // namespace of::volume::detail

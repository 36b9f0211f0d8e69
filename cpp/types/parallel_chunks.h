#pragma once
// For the cpp/types kernels and the plug-ins: [0, n) cut into a fixed number of
// contiguous chunks run in parallel on TBB (the project's one parallel
// runtime). The cut depends only on n and the thread count, and chunk c
// covers lower indices than chunk c + 1, so per-chunk results joined in
// chunk order are deterministic.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>

namespace of::detail {

// How many chunks parallel_chunks(n, min_chunk, per_thread, ...) uses:
// at least min_chunk items each, at most per_thread chunks per thread.
inline size_t chunk_count(size_t n, size_t min_chunk, size_t per_thread = 4) {
    const size_t threads = size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    return std::clamp<size_t>(n / std::max<size_t>(min_chunk, 1), 1, per_thread * threads);
}

// fn(chunk, begin, end) for each of chunk_count(n, min_chunk, per_thread)
// chunks; serial when there is one chunk.
template <class Fn>
void parallel_chunks(size_t n, size_t min_chunk, size_t per_thread, Fn&& fn) {
    const size_t chunks = chunk_count(n, min_chunk, per_thread);
    auto run = [&](size_t c) { fn(c, n * c / chunks, n * (c + 1) / chunks); };
    if (chunks == 1) return run(0);
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<size_t>& r) {
            for (size_t c = r.begin(); c != r.end(); ++c) run(c);
        },
        tbb::simple_partitioner());
}

}  // namespace of::detail

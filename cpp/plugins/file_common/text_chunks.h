#pragma once
// Parallel parsing of line-based text (OBJ, OFF): the buffer is cut into
// runs of whole lines, each run is parsed on its own (TBB, through
// parallel_chunks), and an exception is reported for the lowest run that
// threw, so the error a caller sees is the first in file order whatever
// the thread count.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "openflipper/types/parallel_chunks.h"

namespace of::io {

// Runs below this size are not worth a task of their own. (Differential
// tests of the run joins build with a tiny value, cutting small files into
// many runs.)
#ifndef OF_IO_MIN_TEXT_CHUNK
#define OF_IO_MIN_TEXT_CHUNK (size_t(1) << 16)
#endif
constexpr size_t kMinTextChunk = OF_IO_MIN_TEXT_CHUNK;

// How many runs to cut a text of `bytes` bytes into (a few per thread, so a
// thread slowed by other work does not hold up the rest).
inline size_t text_chunk_count(size_t bytes) { return of::detail::chunk_count(bytes, kMinTextChunk, 4); }

// Cuts [begin, end) into `chunks` runs of whole lines: run c is
// [cuts[c], cuts[c + 1]), each cut is a line start (or end), cuts ascend.
inline std::vector<const char*> line_cuts(const char* begin, const char* end, size_t chunks) {
    std::vector<const char*> cuts(chunks + 1, end);
    cuts[0] = begin;
    for (size_t c = 1; c < chunks; ++c) {
        const char* p = begin + size_t(end - begin) * c / chunks;
        if (p <= cuts[c - 1]) p = cuts[c - 1];
        if (p == begin || p == end || p[-1] == '\n') {
            cuts[c] = p;
            continue;
        }
        const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        cuts[c] = nl ? nl + 1 : end;
    }
    return cuts;
}

// fn(c) for c in [0, n), in parallel; afterwards rethrows the exception of
// the lowest c that threw (the others are dropped).
template <class Fn>
void run_chunks_in_order(size_t n, Fn&& fn) {
    if (n == 0) return;
    std::vector<std::exception_ptr> errors(n);
    of::detail::parallel_chunks(n, 1, n, [&](size_t, size_t b, size_t e) {
        for (size_t c = b; c < e; ++c) try {
                fn(c);
            } catch (...) {
                errors[c] = std::current_exception();
            }
    });
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

// Joins the runs' per-element values (per values per element, count(run)
// elements each) in run order into out: a run without any gets `fill` for
// its elements; out is left alone when no run has any.
template <class Run, class T, class Count>
void join_run_values(const std::vector<Run>& runs, std::vector<T> Run::*values, size_t per, T fill, Count&& count,
                     std::vector<T>& out) {
    size_t total = 0;
    bool some = false;
    for (const Run& r : runs) some |= !(r.*values).empty(), total += per * count(r);
    if (!some) return;
    out.reserve(out.size() + total);
    for (const Run& r : runs) {
        const std::vector<T>& v = r.*values;
        const size_t n = per * count(r);
        if (v.empty())
            out.insert(out.end(), n, fill);
        else
            out.insert(out.end(), v.begin(), v.begin() + std::ptrdiff_t(n));
    }
}

// fn(p) for each '\n' at p in [begin, end), in order (SSE2 where available:
// the counting passes look at line starts only).
template <class Fn>
void for_each_newline(const char* begin, const char* end, Fn&& fn) {
    const char* p = begin;
#if defined(__SSE2__)
    // 64 bytes at a time: one mask, so the bit loop exits mispredicted once
    // per 64 bytes rather than once per 16.
    const __m128i nl = _mm_set1_epi8('\n');
    const auto mask = [&](int i) {
        return uint64_t(unsigned(_mm_movemask_epi8(
            _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i)), nl))));
    };
    for (; end - p >= 64; p += 64) {
        uint64_t m = mask(0) | mask(16) << 16 | mask(32) << 32 | mask(48) << 48;
        for (; m; m &= m - 1) fn(p + __builtin_ctzll(m));
    }
#endif
    for (; p < end; ++p)
        if (*p == '\n') fn(p);
}

}  // namespace of::io

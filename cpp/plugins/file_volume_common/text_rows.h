#pragma once
// Writing big tables of numbers (the text writers' vertex and cell
// sections): rows are formatted in parallel, a batch of chunks at a time,
// and written in order. Numbers use std::to_chars: the shortest text that
// reads back as the same double, so files round-trip exactly.
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/types/parallel_chunks.h"

namespace of::io {

class RowText {
public:
    void real(double v) { put_number(v); }
    void integer(int64_t v) { put_number(v); }
    void text(std::string_view s) { s_.append(s); }
    void put(char c) { s_.push_back(c); }
    void clear() { s_.clear(); }
    const std::string& str() const { return s_; }

private:
    template <class T>
    void put_number(T v) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof(buf), v);
        s_.append(buf, size_t(r.ptr - buf));
    }
    std::string s_;
};

// row(i, text) appends row i's text (with its newline) for i in [0, n).
template <class Row>
void write_rows(OutputFile& out, size_t n, Row&& row) {
    constexpr size_t kRowsPerChunk = 1 << 14;
    const size_t chunks = (n + kRowsPerChunk - 1) / kRowsPerChunk;
    const size_t batch = 4 * of::detail::chunk_count(size_t(-1), 1, 1);
    std::vector<RowText> texts(std::min(chunks, batch));
    for (size_t first = 0; first < chunks; first += batch) {
        const size_t count = std::min(batch, chunks - first);
        of::detail::parallel_chunks(count, 1, count, [&](size_t, size_t b, size_t e) {
            for (size_t c = b; c < e; ++c) {
                RowText& t = texts[c];
                t.clear();
                const size_t lo = (first + c) * kRowsPerChunk, hi = std::min(n, lo + kRowsPerChunk);
                for (size_t i = lo; i < hi; ++i) row(i, t);
            }
        });
        for (size_t c = 0; c < count; ++c) out.put(texts[c].str());
    }
}

}  // namespace of::io

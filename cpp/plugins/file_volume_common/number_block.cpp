#include "openflipper/plugins/file_volume_common/number_block.h"

#include <cstring>

#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/text_chunks.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace of::io {

namespace {

bool is_separator(char c, NumberSyntax s) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || (s.commas && c == ',');
}

// Whether the token at p (not a blank) can start a number.
bool starts_number(const char* p, const char* end) {
    const char c = *p;
    if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') return true;
    double d;
    return parse_real(p, end, d) != nullptr;  // nan, inf
}

// Whether the line starting at p holds a number first (or nothing).
bool numeric_line(const char* p, const char* end, NumberSyntax s) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || (s.commas && *p == ','))) ++p;
    if (p == end || *p == '\n' || (s.comments && *p == '#')) return true;
    return starts_number(p, end);
}

const char* skip_separators(const char* p, const char* e, NumberSyntax s) {
    for (;;) {
        while (p < e && is_separator(*p, s)) ++p;
        if (s.comments && p < e && *p == '#') {
            while (p < e && *p != '\n') ++p;
            continue;
        }
        return p;
    }
}

template <class T>
const char* parse_one(const char* p, const char* limit, T& out) {
    if constexpr (std::is_same_v<T, int64_t>) {
        return parse_int(p, limit, out);
    } else {
        return parse_real(p, limit, out);
    }
}

template <class T>
NumberArray<T> parse_block(const std::string& path, const char* file_begin, const char* begin, const char* end,
                           NumberSyntax syntax) {
    const size_t chunks = text_chunk_count(size_t(end - begin));
    const std::vector<const char*> cuts = line_cuts(begin, end, chunks);
    std::vector<NumberArray<T>> parts(chunks);
    run_chunks_in_order(chunks, [&](size_t c) {
        const char* p = cuts[c];
        const char* e = cuts[c + 1];
        NumberArray<T>& out = parts[c];
        out.reserve(size_t(e - p) / 4 + 16);
        for (;;) {
            p = skip_separators(p, e, syntax);
            if (p >= e) break;
            T v;
            const char* q = parse_one(p, end, v);
            if (!q || (q < e && !is_separator(*q, syntax) && !(syntax.comments && *q == '#')))
                fail_at_line(path, file_begin, p,
                             std::string(std::is_same_v<T, int64_t> ? "expected an integer" : "expected a number") +
                                 ", found " + quote_token(p, e));
            out.push_back(v);
            p = q;
        }
    });
    if (chunks == 1) return std::move(parts[0]);
    std::vector<size_t> at(chunks + 1, 0);
    for (size_t c = 0; c < chunks; ++c) at[c + 1] = at[c] + parts[c].size();
    NumberArray<T> all(at[chunks]);
    of::detail::parallel_chunks(chunks, 1, chunks, [&](size_t, size_t b, size_t e) {
        for (size_t c = b; c < e; ++c)
            if (!parts[c].empty()) std::memcpy(all.data() + at[c], parts[c].data(), parts[c].size() * sizeof(T));
    });
    return all;
}

}  // namespace

const char* end_of_numbers(const char* p, const char* end, NumberSyntax syntax) {
    if (p >= end) return end;
    if (!numeric_line(p, end, syntax)) return p;
    // Check the line after every newline; the common line starts with a digit or '-'.
    const auto check = [&](const char* nl) -> const char* {
        const char* line = nl + 1;
        if (line >= end) return end;
        const char c = *line;
        if ((c >= '0' && c <= '9') || c == '-') return nullptr;
        return numeric_line(line, end, syntax) ? nullptr : line;
    };
    const char* q = p;
#if defined(__SSE2__)
    const __m128i nl = _mm_set1_epi8('\n');
    for (; end - q >= 16; q += 16) {
        unsigned mask = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q)), nl)));
        while (mask) {
            const int bit = __builtin_ctz(mask);
            mask &= mask - 1;
            if (const char* stop = check(q + bit)) return stop;
        }
    }
#endif
    for (; q < end; ++q)
        if (*q == '\n')
            if (const char* stop = check(q)) return stop;
    return end;
}

NumberArray<int64_t> parse_integers(const std::string& path, const char* file_begin, const char* begin, const char* end,
                                    NumberSyntax syntax) {
    return parse_block<int64_t>(path, file_begin, begin, end, syntax);
}

NumberArray<double> parse_reals(const std::string& path, const char* file_begin, const char* begin, const char* end,
                                NumberSyntax syntax) {
    return parse_block<double>(path, file_begin, begin, end, syntax);
}

const char* token_position(const char* begin, const char* end, size_t k, NumberSyntax syntax) {
    const char* p = begin;
    for (size_t i = 0;; ++i) {
        p = skip_separators(p, end, syntax);
        if (p >= end || i == k) return p;
        while (p < end && !is_separator(*p, syntax)) ++p;
    }
}

bool TextCursor::at_end() {
    skip_space();
    return p >= end;
}

void TextCursor::skip_space() { p = skip_separators(p, end, syntax); }

std::string TextCursor::word() {
    skip_space();
    const char* q = p;
    while (q < end && !is_separator(*q, syntax)) ++q;
    std::string w(p, q);
    p = q;
    return w;
}

std::string TextCursor::rest_of_line() {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    const char* q = p;
    while (q < end && *q != '\n') ++q;
    const char* e = q;
    while (e > p && (e[-1] == '\r' || e[-1] == ' ' || e[-1] == '\t')) --e;
    std::string line(p, e);
    p = q < end ? q + 1 : q;
    return line;
}

int64_t TextCursor::integer(const char* what) {
    skip_space();
    int64_t v = 0;
    const char* q = p < end ? parse_int(p, end, v) : nullptr;
    if (!q || (q < end && !is_separator(*q, syntax) && *q != '#'))
        fail(std::string("expected ") + what + ", found " + quote_token(p, end));
    p = q;
    return v;
}

double TextCursor::real(const char* what) {
    skip_space();
    double v = 0;
    const char* q = p < end ? parse_real(p, end, v) : nullptr;
    if (!q) fail(std::string("expected ") + what + ", found " + quote_token(p, end));
    p = q;
    return v;
}

void TextCursor::next_line() {
    while (p < end && *p != '\n') ++p;
    if (p < end) ++p;
}

void TextCursor::fail(const std::string& what) const { fail_at(p, what); }

void TextCursor::fail_at(const char* at, const std::string& what) const { fail_at_line(path, file_begin, at, what); }

}  // namespace of::io

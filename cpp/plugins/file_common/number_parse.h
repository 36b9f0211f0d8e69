#pragma once
// Number parsing on raw character ranges (no locale, no iostreams):
// fast_float for reals, a plain loop for integers. Each function parses one
// number starting exactly at p and returns the position after it, or
// nullptr when there is no valid number there (the caller reports where).
#include <fast_float/fast_float.h>

#include <cstdint>
#include <limits>

namespace of::io {

// A real number: "1", "-2.", "+3.1e2", ".5", "nan", "inf". A leading '+' is
// accepted (fast_float alone rejects it). The number must end at a
// delimiter: "3.1+e2" is rejected rather than read as 3.1.
template <class T>
inline const char* parse_real(const char* p, const char* end, T& out) {
    if (p < end && *p == '+') ++p;
    auto r = fast_float::from_chars(p, end, out);
    if (r.ec != std::errc() || r.ptr == p) return nullptr;
    const char* q = r.ptr;
    if (q < end && !(*q == ' ' || *q == '\t' || *q == '\n' || *q == '\r' || *q == '/' || *q == '#' || *q == ','))
        return nullptr;
    return q;
}

// A signed decimal integer that fits in int64 ("-12", "+3"). Trailing
// characters are left to the caller (OBJ's "1/2/3" continues with '/').
inline const char* parse_int(const char* p, const char* end, int64_t& out) {
    bool neg = false;
    if (p < end && (*p == '-' || *p == '+')) neg = *p++ == '-';
    const char* start = p;
    uint64_t v = 0;
    while (p < end && unsigned(*p - '0') < 10u) {
        if (v > (uint64_t(std::numeric_limits<int64_t>::max()) - 9) / 10) return nullptr;  // overflow
        v = v * 10 + uint64_t(*p - '0');
        ++p;
    }
    if (p == start) return nullptr;
    out = neg ? -int64_t(v) : int64_t(v);
    return p;
}

// An integer followed by a delimiter (blank, line end, '#' or the end).
inline const char* parse_int_token(const char* p, const char* end, int64_t& out) {
    const char* q = parse_int(p, end, out);
    if (q && q < end && !(*q == ' ' || *q == '\t' || *q == '\n' || *q == '\r' || *q == '#')) return nullptr;
    return q;
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_space(char c) { return is_blank(c) || c == '\n'; }

// Skips blanks (not newlines).
inline const char* skip_blanks(const char* p, const char* end) {
    while (p < end && is_blank(*p)) ++p;
    return p;
}
// Skips blanks and newlines.
inline const char* skip_space(const char* p, const char* end) {
    while (p < end && is_space(*p)) ++p;
    return p;
}
// Skips blanks, newlines and '#' comments up to their line end.
inline const char* skip_space_and_comments(const char* p, const char* end) {
    for (;;) {
        while (p < end && is_space(*p)) ++p;
        if (p < end && *p == '#') {
            while (p < end && *p != '\n') ++p;
            continue;
        }
        return p;
    }
}

}  // namespace of::io

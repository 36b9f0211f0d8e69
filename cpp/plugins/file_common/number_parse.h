#pragma once
// Number parsing on raw character ranges (no locale, no iostreams):
// fast_float for reals, a plain loop for integers. Each function parses one
// number starting exactly at p and returns the position after it, or
// nullptr when there is no valid number there (the caller reports where).
#include <fast_float/fast_float.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace of::io {

namespace detail {

inline bool is_delimiter(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '/' || c == '#' || c == ',';
}

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
// Eight digits at a time (SWAR, as fast_float does): text is mostly short
// numbers, so a loop per digit is what a parser spends its time on.
inline uint64_t load8(const char* p) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    return w;
}
// How many of the 8 bytes of w, from the first, are ASCII digits.
inline int digit_run(uint64_t w) {
    const uint64_t t = w ^ 0x3030303030303030ull;  // digits -> 0..9
    // High bit per byte where t > 9; a carry only spoils bytes after the first such byte.
    const uint64_t non_digit = ((t + 0x7676767676767676ull) | t) & 0x8080808080808080ull;
    return non_digit ? __builtin_ctzll(non_digit) >> 3 : 8;
}
// The value of the first n (1..8) bytes of w, all digits.
inline uint64_t digits_value(uint64_t w, int n) {
    uint64_t v = (w ^ 0x3030303030303030ull) << (8 * (8 - n));  // leading zeros in front
    v = (v * 10) + (v >> 8);
    v = (((v & 0x000000FF000000FFull) * 0x000F424000000064ull) +
         (((v >> 16) & 0x000000FF000000FFull) * 0x0000271000000001ull)) >> 32;
    return uint32_t(v);
}
// Appends up to 8 digits at p to m; returns how many (0 when p is not a digit).
inline int digits8(const char* p, uint64_t& m) {
    const uint64_t w = load8(p);
    const int n = digit_run(w);
    if (n) {
        static constexpr uint64_t pow10[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
        m = m * pow10[n] + digits_value(w, n);
    }
    return n;
}
// " 123": a blank at p, then an index of 1 to 7 digits (8 bytes readable
// after the blank). Returns how many digits, the value in *v; 0 for
// anything else (no blank, no digit, 8 or more digits, too near the end).
inline int blank_then_index(const char* p, const char* end, uint64_t* v) {
    if (*p != ' ' || end - p < 9) return 0;
    const uint64_t w = load8(p + 1);
    const int n = digit_run(w);
    if (n == 0 || n == 8) return 0;
    *v = digits_value(w, n);
    return n;
}
#define OF_IO_SWAR_DIGITS 1
#endif

// Plain decimals ("-0.0123", "42", "7.") with at most 19 digits whose value
// m / 10^k is exact in a double (m < 2^53, k <= 22: Clinger's fast path,
// the one fast_float takes for them): correctly rounded like fast_float.
// Returns nullptr for anything else, which fast_float then reads.
inline const char* parse_plain_decimal(const char* p, const char* end, double& out) {
#ifdef OF_IO_SWAR_DIGITS
    if (end - p < 64) return nullptr;  // room for the 8-byte reads below (at most 46 bytes)
    const bool neg = *p == '-';
    p += neg;
    uint64_t m = 0;
    int digits = 0, n;
    while ((n = digits8(p, m)) == 8 && digits < 16) p += 8, digits += 8;
    p += n, digits += n;
    if (digits == 0 || digits > 19) return nullptr;
    int k = 0;
    if (*p == '.') {
        ++p;
        while ((n = digits8(p, m)) == 8 && digits + k < 16) p += 8, k += 8;
        p += n, k += n;
        if (digits + k > 19 || k > 22) return nullptr;
    }
    if (m >= (uint64_t(1) << 53) || !is_delimiter(*p)) return nullptr;  // 'e', or more digits
    static constexpr double pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                  1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    // The sign as a bit, not a branch: signs in a mesh file are a coin toss.
    uint64_t bits;
    const double v = double(m) / pow10[k];
    std::memcpy(&bits, &v, 8);
    bits |= uint64_t(neg) << 63;
    std::memcpy(&out, &bits, 8);
    return p;
#else
    (void)p, (void)end, (void)out;
    return nullptr;
#endif
}

}  // namespace detail

// A real number: "1", "-2.", "+3.1e2", ".5", "nan", "inf". A leading '+' is
// accepted (fast_float alone rejects it). The number must end at a
// delimiter: "3.1+e2" is rejected rather than read as 3.1.
template <class T>
inline const char* parse_real(const char* p, const char* end, T& out) {
    if (p < end && *p == '+') ++p;
    if constexpr (std::is_same_v<T, double>)
        if (const char* q = detail::parse_plain_decimal(p, end, out)) return q;
    auto r = fast_float::from_chars(p, end, out);
    if (r.ec != std::errc() || r.ptr == p) return nullptr;
    const char* q = r.ptr;
    if (q < end && !detail::is_delimiter(*q)) return nullptr;
    return q;
}

// A signed decimal integer that fits in int64 ("-12", "+3"). Trailing
// characters are left to the caller (OBJ's "1/2/3" continues with '/').
inline const char* parse_int(const char* p, const char* end, int64_t& out) {
    bool neg = false;
    if (p < end && (*p == '-' || *p == '+')) neg = *p++ == '-';
    const char* start = p;
    uint64_t v = 0;
#ifdef OF_IO_SWAR_DIGITS
    if (end - p >= 8) {  // up to 8 digits at once; longer numbers go on below
        const int n = detail::digits8(p, v);
        p += n;
        if (n < 8) {
            if (n == 0) return nullptr;
            out = neg ? -int64_t(v) : int64_t(v);
            return p;
        }
    }
#endif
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

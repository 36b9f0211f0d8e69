#pragma once
// BinaryReader: little- or big-endian reads from a byte range with bounds
// checks; running past the end throws FileFormatError naming the byte
// offset. need(n) checks once so a loop can then use the unchecked reads.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include "openflipper/plugins/file_common/location.h"

namespace of::io {

template <class T>
inline T byteswap_value(T v) {
    static_assert(std::is_arithmetic_v<T>);
    if constexpr (sizeof(T) == 1) {
        return v;
    } else {
        using U = std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>;
        U u;
        std::memcpy(&u, &v, sizeof(T));
        if constexpr (sizeof(T) == 2) u = __builtin_bswap16(u);
        if constexpr (sizeof(T) == 4) u = __builtin_bswap32(u);
        if constexpr (sizeof(T) == 8) u = __builtin_bswap64(u);
        std::memcpy(&v, &u, sizeof(T));
        return v;
    }
}

// Value of type T stored at p (unaligned) in the given byte order.
template <class T>
inline T load_value(const char* p, bool big_endian) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    constexpr bool host_big = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
    return big_endian != host_big ? byteswap_value(v) : v;
}

class BinaryReader {
public:
    // Reads [begin, end); offsets in messages count from file_begin.
    BinaryReader(const char* file_begin, const char* begin, const char* end, const std::string& path, bool big_endian)
        : file_begin_(file_begin), p_(begin), end_(end), path_(path), big_(big_endian) {}

    size_t offset() const { return size_t(p_ - file_begin_); }
    size_t remaining() const { return size_t(end_ - p_); }
    const char* pos() const { return p_; }
    bool at_end() const { return p_ >= end_; }
    bool big_endian() const { return big_; }

    // Throws unless n more bytes are available; `what` names what was being read.
    void need(size_t n, const char* what = "data") const {
        if (n > remaining())
            fail("unexpected end of file while reading " + std::string(what) + " (need " + std::to_string(n) +
                 " bytes, " + std::to_string(remaining()) + " left)");
    }
    template <class T>
    T read(const char* what = "data") {
        need(sizeof(T), what);
        return read_unchecked<T>();
    }
    template <class T>
    T read_unchecked() {
        T v = load_value<T>(p_, big_);
        p_ += sizeof(T);
        return v;
    }
    void skip(size_t n, const char* what = "data") {
        need(n, what);
        p_ += n;
    }
    [[noreturn]] void fail(const std::string& what) const { fail_at_byte(path_, offset(), what); }

private:
    const char* file_begin_;
    const char* p_;
    const char* end_;
    const std::string& path_;
    bool big_;
};

}  // namespace of::io

#include "openflipper/plugins/file_common/text_encoding.h"

#include <algorithm>
#include <cstring>

#include "openflipper/plugins/file_common/location.h"

namespace of::io {

size_t check_text_encoding(const std::string& path, const char* data, size_t size) {
    auto u = [&](size_t i) { return i < size ? (unsigned char)data[i] : 0x100u; };
    const char* hint = "; convert it to ASCII or UTF-8";
    if (u(0) == 0x00 && u(1) == 0x00 && u(2) == 0xFE && u(3) == 0xFF)
        fail_at_byte(path, 0, std::string("file is UTF-32 (big-endian) encoded") + hint);
    if (u(0) == 0xFF && u(1) == 0xFE && u(2) == 0x00 && u(3) == 0x00)
        fail_at_byte(path, 0, std::string("file is UTF-32 (little-endian) encoded") + hint);
    if (u(0) == 0xFE && u(1) == 0xFF) fail_at_byte(path, 0, std::string("file is UTF-16 (big-endian) encoded") + hint);
    if (u(0) == 0xFF && u(1) == 0xFE) fail_at_byte(path, 0, std::string("file is UTF-16 (little-endian) encoded") + hint);
    if (u(0) == 0xEF && u(1) == 0xBB && u(2) == 0xBF) return 3;
    // UTF-16 without a byte-order mark: every other byte is NUL.
    const size_t n = std::min<size_t>(size, 1024);
    const char* nul = static_cast<const char*>(std::memchr(data, 0, n));
    if (nul) {
        size_t zeros_even = 0, zeros_odd = 0;
        for (size_t i = 0; i < n; ++i)
            if (data[i] == 0) ++(i % 2 ? zeros_odd : zeros_even);
        if (zeros_even * 3 > n) fail_at_byte(path, 0, std::string("file looks UTF-16 (big-endian) encoded") + hint);
        if (zeros_odd * 3 > n) fail_at_byte(path, 0, std::string("file looks UTF-16 (little-endian) encoded") + hint);
        fail_at_byte(path, size_t(nul - data), "NUL byte in a text file (binary data?)");
    }
    return 0;
}

}  // namespace of::io

#pragma once
// OutputFile: a buffered, append-only file writer for the format writers
// (POSIX write in 1 MiB chunks, no iostreams). Numbers are written with
// std::to_chars: the shortest text that reads back to the same double.
// Every failure throws FileSystemError naming the file and the errno.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "openflipper/plugins/file_common/binary_reader.h"

namespace of::io {

class OutputFile {
public:
    explicit OutputFile(const std::string& path);  // creates or truncates
    ~OutputFile();                                 // closes without reporting errors: call close()
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void put(std::string_view s) {
        if (s.empty()) return;  // an empty view may hold no pointer: memcpy must not see it
        reserve(s.size());
        std::memcpy(buf_.data() + used_, s.data(), s.size());
        used_ += s.size();
    }
    void put(char c) {
        reserve(1);
        buf_[used_++] = c;
    }
    void put_real(double v);  // shortest round-trip form
    void put_real(float v);
    void put_int(int64_t v);
    // Binary value in the given byte order.
    template <class T>
    void put_binary(T v, bool big_endian = false) {
        constexpr bool host_big = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
        if (big_endian != host_big) v = byteswap_value(v);
        reserve(sizeof(T));
        std::memcpy(buf_.data() + used_, &v, sizeof(T));
        used_ += sizeof(T);
    }
    // Flushes and closes; throws if any write failed.
    void close();

private:
    void reserve(size_t n) {
        if (used_ + n > buf_.size()) flush(n);
    }
    void flush(size_t need = 0);

    std::string path_;
    int fd_ = -1;
    std::vector<char> buf_;
    size_t used_ = 0;
};

}  // namespace of::io

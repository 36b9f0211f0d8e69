#pragma once
// Checks that a text format's input is ASCII/UTF-8: UTF-16 and UTF-32
// files (with or without a byte-order mark) get a clear error naming the
// encoding instead of a confusing parse error.
#include <cstddef>
#include <string>

namespace of::io {

// Returns the number of bytes to skip (3 for a UTF-8 byte-order mark, else
// 0). Throws FileFormatError for UTF-16/32 input or binary data (NUL bytes
// in the first kilobyte).
size_t check_text_encoding(const std::string& path, const char* data, size_t size);

}  // namespace of::io

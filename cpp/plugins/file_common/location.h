#pragma once
// Error locations for readers: "line 12" in text, "byte 4096" in binary
// input. Line numbers are computed only when an error is raised, so the
// scanners carry no line counter in their inner loops.
#include <cstddef>
#include <string>

namespace of::io {

// 1-based line of position p in [begin, ...).
size_t line_number(const char* begin, const char* p);

// Throws FileFormatError(path, "line N", what) for position p of a text buffer.
[[noreturn]] void fail_at_line(const std::string& path, const char* begin, const char* p, const std::string& what);
// Throws FileFormatError(path, "byte N", what).
[[noreturn]] void fail_at_byte(const std::string& path, size_t offset, const std::string& what);
// Throws FileFormatError(path, "", what): problems of the file as a whole.
[[noreturn]] void fail_file(const std::string& path, const std::string& what);

// The text at p up to the next blank or line end, shortened, for messages ("'3.1+e2'").
std::string quote_token(const char* p, const char* end);

}  // namespace of::io

#include "openflipper/plugins/file_common/location.h"

#include <algorithm>

#include "openflipper/core/errors.h"

namespace of::io {

size_t line_number(const char* begin, const char* p) { return 1 + size_t(std::count(begin, p, '\n')); }

void fail_at_line(const std::string& path, const char* begin, const char* p, const std::string& what) {
    throw FileFormatError(path, "line " + std::to_string(line_number(begin, p)), what);
}

void fail_at_byte(const std::string& path, size_t offset, const std::string& what) {
    throw FileFormatError(path, "byte " + std::to_string(offset), what);
}

void fail_file(const std::string& path, const std::string& what) { throw FileFormatError(path, "", what); }

std::string quote_token(const char* p, const char* end) {
    const char* q = p;
    while (q < end && q - p < 40 && *q != ' ' && *q != '\t' && *q != '\n' && *q != '\r') ++q;
    std::string s;
    for (const char* c = p; c < q; ++c) s += (*c >= 32 && *c < 127) ? *c : '?';
    if (s.empty()) return q < end ? "end of line" : "end of file";
    return "'" + s + "'";
}

}  // namespace of::io

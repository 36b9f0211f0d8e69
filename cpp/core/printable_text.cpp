#include "openflipper/core/printable_text.h"

#include <cstdint>

namespace of {

namespace {

// Length of the well-formed UTF-8 character at s[0] that is not a control
// character (C0, DEL, C1), or 0.
size_t printable_char(std::string_view s) {
    const auto b = [&](size_t i) { return i < s.size() ? uint8_t(s[i]) : uint8_t(0); };
    const auto cont = [&](size_t i) { return (b(i) & 0xC0) == 0x80; };
    const uint8_t c = b(0);
    if (c >= 0x20 && c < 0x7F) return 1;
    if (c >= 0xC2 && c <= 0xDF) return cont(1) && !(c == 0xC2 && b(1) < 0xA0) ? 2 : 0;  // C1 controls: C2 80..9F
    if (c >= 0xE0 && c <= 0xEF) {
        if (!cont(1) || !cont(2)) return 0;
        if (c == 0xE0 && b(1) < 0xA0) return 0;  // overlong
        if (c == 0xED && b(1) >= 0xA0) return 0;  // UTF-16 surrogates
        return 3;
    }
    if (c >= 0xF0 && c <= 0xF4) {
        if (!cont(1) || !cont(2) || !cont(3)) return 0;
        if ((c == 0xF0 && b(1) < 0x90) || (c == 0xF4 && b(1) >= 0x90)) return 0;  // overlong, beyond U+10FFFF
        return 4;
    }
    return 0;
}

}  // namespace

std::string printable_text(std::string_view text, bool keep_line_breaks) {
    std::string out;
    out.reserve(text.size());
    static constexpr char kHex[] = "0123456789abcdef";
    for (size_t i = 0; i < text.size();) {
        if (const size_t n = printable_char(text.substr(i))) {
            out.append(text.data() + i, n);
            i += n;
            continue;
        }
        const char c = text[i++];
        if (keep_line_breaks && (c == '\n' || c == '\t')) out += c;
        else if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c == '\r') out += "\\r";
        else out += {'\\', 'x', kHex[uint8_t(c) >> 4], kHex[uint8_t(c) & 15]};
    }
    return out;
}

}  // namespace of

#pragma once
// Text: names and messages are valid UTF-8. Bytes that are not (a file
// name from another system, a tampered log, a header word a reader quotes)
// are made text here, once, instead of failing later wherever the text is
// shown (Python turns every message into a str).
#include <string>
#include <string_view>

namespace of {

// True if s is well-formed UTF-8 (no overlong forms, no surrogates).
bool is_utf8(std::string_view s);
// s with every byte that is not part of a well-formed UTF-8 sequence
// replaced by U+FFFD.
std::string to_utf8(std::string_view s);
// The Python str literal of s ('...'): well-formed UTF-8 stays as it is,
// every other byte becomes a surrogate escape \udcXX, as Python's
// filesystem encoding decodes it (os.fsdecode), so a path round-trips.
std::string python_str_literal(std::string_view s);
// text with every byte that is not part of a printable UTF-8 character
// written as \xNN (tab, line feed and carriage return as \t, \n, \r), so the
// result is valid UTF-8 without control characters. keep_line_breaks keeps
// '\n' and '\t' as they are (log messages of several lines).
std::string printable_text(std::string_view text, bool keep_line_breaks = false);

}  // namespace of

#pragma once
// Text: names and messages are valid UTF-8. Bytes that are not (a file
// name from another system, a tampered log) are made text here, once,
// instead of failing later wherever the text is shown.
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

}  // namespace of

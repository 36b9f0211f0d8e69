#pragma once
// Text from untrusted bytes made fit for a message: file readers quote what
// they found (a header word, a token), and Python turns every error and log
// message into a str, which needs valid UTF-8.
#include <string>
#include <string_view>

namespace of {

// text with every byte that is not part of a printable UTF-8 character
// written as \xNN (tab, line feed and carriage return as \t, \n, \r), so the
// result is valid UTF-8 without control characters. keep_line_breaks keeps
// '\n' and '\t' as they are (log messages of several lines).
std::string printable_text(std::string_view text, bool keep_line_breaks = false);

}  // namespace of

#pragma once
// Blocks of numbers in the text volume formats (Medit, Gmsh, VTK, .ovm,
// .hedra, Abaqus): a run of lines that hold only numbers, whatever their
// layout, parsed in parallel (TBB, through parallel_chunks) into one flat
// array. Readers find where a block ends, parse it, then interpret the
// flat numbers (records, counts, tags) in a cheap pass of their own.
// Errors name the file and line of the first bad token in file order.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "openflipper/memory/uninitialized_allocator.h"

namespace of::io {

template <class T>
using NumberArray = std::vector<T, memory::UninitializedAllocator<T>>;

// How the tokens of a block are separated.
struct NumberSyntax {
    bool commas = false;    // ',' separates too (Abaqus)
    bool comments = false;  // '#' starts a comment up to the line end (Medit, .ovm)
};

// The start of the first line at or after p (a line start) whose first
// token is not a number (a keyword, "$End...", "*ELEMENT"), or end.
const char* end_of_numbers(const char* p, const char* end, NumberSyntax syntax = {});

// Every number in [begin, end) (file_begin: for line numbers in errors).
// Integers must fit int64; reals are read with fast_float (Gmsh's and
// VTK's "1e+05", "nan" included). Throws FileFormatError naming the line.
NumberArray<int64_t> parse_integers(const std::string& path, const char* file_begin, const char* begin, const char* end,
                                    NumberSyntax syntax = {});
NumberArray<double> parse_reals(const std::string& path, const char* file_begin, const char* begin, const char* end,
                                NumberSyntax syntax = {});

// The position of token k (0-based) of [begin, end), for messages about
// a value found bad after parsing; end when there are fewer tokens.
const char* token_position(const char* begin, const char* end, size_t k, NumberSyntax syntax = {});

// Line-oriented scanning of the headers between blocks.
struct TextCursor {
    const std::string& path;
    const char* file_begin;
    const char* p;
    const char* end;
    NumberSyntax syntax{};

    bool at_end();                      // only blanks (and comments) left
    void skip_space();                  // blanks, newlines and comments
    std::string word();                 // the next token ("" at the end)
    std::string rest_of_line();         // the rest of the current line, trimmed; moves to the next line
    int64_t integer(const char* what);  // the next token as an integer; throws naming what was expected
    double real(const char* what);
    void next_line();                   // past the next newline
    [[noreturn]] void fail(const std::string& what) const;
    [[noreturn]] void fail_at(const char* at, const std::string& what) const;
};

}  // namespace of::io

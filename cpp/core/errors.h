#pragma once
// Exception classes of the framework. Bindings map each to a Python class
// (InvalidInput -> ValueError, FileFormatError -> openflipper.FileFormatError...).
#include <stdexcept>
#include <string>

namespace of {

// Misuse: bad argument values, wrong object type, out-of-range parameters.
class InvalidInput : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// An index outside its bound (maps to Python's IndexError).
class IndexOutOfRange : public std::out_of_range {
public:
    using std::out_of_range::out_of_range;
};

// A file that cannot be parsed. The message names the file, where (line or
// byte offset) and what is wrong, as printable text: bytes quoted from the
// file that are not printable UTF-8 are escaped ('\xde').
class FileFormatError : public std::runtime_error {
public:
    FileFormatError(const std::string& path, const std::string& where, const std::string& what);
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// A handle whose object was removed from its scene.
class ObjectDeletedError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A plug-in that cannot be loaded or used.
class PluginError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A job that was cancelled before it finished.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace of

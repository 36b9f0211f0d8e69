#pragma once
// FileSystemError: an operating-system error on a file, with what was being
// done and the errno. Bindings map it to Python's OSError, whose subclass
// follows the errno (PermissionError, IsADirectoryError, FileNotFoundError...).
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "openflipper/core/text.h"

namespace of {

class FileSystemError : public std::runtime_error {
public:
    FileSystemError(const std::string& path, int code, const std::string& action)
        : std::runtime_error(printable_text(path + ": " + action + ": " + std::strerror(code))),
          path_(path),
          code_(code),
          action_(action) {}
    const std::string& path() const { return path_; }
    int code() const { return code_; }
    const std::string& action() const { return action_; }  // "cannot create the file"

private:
    std::string path_;
    int code_;
    std::string action_;
};

}  // namespace of

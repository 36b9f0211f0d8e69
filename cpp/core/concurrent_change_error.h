#pragma once
// ConcurrentChangeError: a change computed on a copy of an object (a
// background job) found the object edited meanwhile and was not applied,
// so the newer edits stay (maps to openflipper.ConcurrentChangeError, a
// RuntimeError).
#include <stdexcept>

namespace of {

class ConcurrentChangeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace of

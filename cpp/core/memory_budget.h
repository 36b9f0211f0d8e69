#pragma once
// Memory budget: work whose result cannot fit is refused before it starts,
// with the estimate and the limit, instead of ending in an allocation
// failure half-way (or the kernel's OOM killer). The limit is what the
// process may still allocate: the smaller of the system's available memory
// (MemAvailable) and the headroom under its address-space and data limits
// (RLIMIT_AS, RLIMIT_DATA, as `ulimit -v` or a batch scheduler sets them).
#include <cstddef>
#include <stdexcept>
#include <string>

namespace of {

// Work refused because it would need more memory than is available (maps
// to openflipper.MemoryLimitError, a MemoryError).
class MemoryLimitError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bytes this process may still allocate now (see above).
size_t memory_available();

// Throws MemoryLimitError "<what> needs about 1.4 GiB (estimate), more than
// the 0.9 GiB this process may still allocate" when estimate_bytes (a
// double: estimates overflow size_t) exceeds memory_available().
void require_memory(double estimate_bytes, const std::string& what);

// "1.4 GiB", "730 MiB", "3.0e+12 GiB": sizes for messages.
std::string bytes_text(double bytes);

}  // namespace of

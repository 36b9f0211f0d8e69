#include "openflipper/core/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>

namespace of {

namespace {

constexpr size_t kUnknown = std::numeric_limits<size_t>::max();

size_t mem_available() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    size_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
        if (key == "MemAvailable:") return kib * 1024;
    return kUnknown;
}

// Pages of the process now: total address space and data (statm fields 1 and 6).
void process_pages(size_t* total, size_t* data) {
    *total = *data = 0;
    std::ifstream in("/proc/self/statm");
    size_t resident = 0, shared = 0, text = 0, lib = 0;
    in >> *total >> resident >> shared >> text >> lib >> *data;
}

size_t headroom(int resource, size_t used) {
    struct rlimit r {};
    if (::getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return kUnknown;
    return size_t(r.rlim_cur) > used ? size_t(r.rlim_cur) - used : 0;
}

}  // namespace

size_t memory_available() {
    const size_t page = size_t(::sysconf(_SC_PAGESIZE));
    size_t total = 0, data = 0;
    process_pages(&total, &data);
    return std::min({mem_available(), headroom(RLIMIT_AS, total * page), headroom(RLIMIT_DATA, data * page)});
}

std::string bytes_text(double bytes) {
    char buf[64];
    if (bytes < double(1 << 30)) std::snprintf(buf, sizeof buf, "%.0f MiB", bytes / double(1 << 20));
    else if (bytes < 1e6 * double(1 << 30)) std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / double(1 << 30));
    else std::snprintf(buf, sizeof buf, "%.1e GiB", bytes / double(1 << 30));
    return buf;
}

void require_memory(double estimate_bytes, const std::string& what) {
    const size_t available = memory_available();
    if (available == kUnknown || estimate_bytes <= double(available)) return;
    throw MemoryLimitError(what + " needs about " + bytes_text(estimate_bytes) + " (estimate), more than the " +
                           bytes_text(double(available)) + " this process may still allocate");
}

}  // namespace of

#pragma once
// The shared body of every reader fuzz target (one target per reader, each a
// few lines). The input bytes go into an in-memory file (memfd) and the
// reader gets its /proc/self/fd path, so it runs exactly as its plug-in
// calls it (a path in, mmap or ifstream inside) without touching the disk.
// Only FileFormatError may leave a reader: any other exception escapes
// LLVMFuzzerTestOneInput and libFuzzer reports it as a crash.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_format_registry.h"
#include "openflipper/core/logger.h"

namespace of::fuzz {

using Reader = std::unique_ptr<DataObject> (*)(const std::string& path, const FileOptions& opts);

// Options derived from the input size (invisible to the format, stable for a
// given input, so a crash reproduces from its file alone): odd sizes read
// polygons as triangles, and with point_cloud_bit every other pair of sizes
// asks for a PointCloud.
inline FileOptions options_for(size_t size, bool point_cloud_bit = false) {
    FileOptions o;
    o.force_triangles = size & 1;
    if (point_cloud_bit && (size & 2)) o.prefer_type = "PointCloud";
    return o;
}

inline int read_bytes(Reader read, const uint8_t* data, size_t size, const FileOptions& opts) {
    static const int fd = [] {
        Logger::instance().add_sink([](const LogRecord&) {});  // warnings are expected: keep stderr quiet
        const int f = ::memfd_create("of_fuzz_input", 0);
        if (f < 0) std::abort();
        return f;
    }();
    static const std::string path = "/proc/self/fd/" + std::to_string(fd);
    if (::ftruncate(fd, 0) != 0 || (size && ::pwrite(fd, data, size, 0) != ssize_t(size))) std::abort();
    try {
        if (!read(path, opts)) std::abort();  // a reader returns an object or throws
    } catch (const FileFormatError&) {
    }
    return 0;
}

}  // namespace of::fuzz
